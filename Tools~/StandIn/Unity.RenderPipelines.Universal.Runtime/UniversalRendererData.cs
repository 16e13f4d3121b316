namespace UnityEngine.Rendering.Universal
{
    // Base list shortened to the base class: the stand-in declares none of URP's interfaces.
    public class UniversalRendererData : ScriptableRendererData
    {
        public CopyDepthMode copyDepthMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public DepthPrimingMode depthPrimingMode { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
    }
}
