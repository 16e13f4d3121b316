using System;

namespace UnityEngine.Rendering.Universal
{
    // Base list shortened to the base class: the stand-in declares none of URP's interfaces.
    public class UniversalRenderPipelineAsset : RenderPipelineAsset<UniversalRenderPipeline>
    {
        public bool supportsCameraOpaqueTexture { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public bool supportsCameraDepthTexture { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public ScriptableRenderer scriptableRenderer => throw StandInEngine.Missing();
        public ScriptableRenderer GetRenderer(int index) => throw StandInEngine.Missing();
        // Editor only in URP 17 (inside #if UNITY_EDITOR): callers guard it themselves.
        public static UniversalRenderPipelineAsset Create(ScriptableRendererData rendererData = null) => throw StandInEngine.Missing();
        public ReadOnlySpan<ScriptableRendererData> rendererDataList => throw StandInEngine.Missing();
        public int msaaSampleCount { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public float renderScale { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
    }
}
