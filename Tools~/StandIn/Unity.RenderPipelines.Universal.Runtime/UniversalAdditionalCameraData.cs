namespace UnityEngine.Rendering.Universal
{
    // Base list shortened to the base class: the stand-in declares none of URP's interfaces.
    public class UniversalAdditionalCameraData : MonoBehaviour
    {
        public void SetRenderer(int index) => throw StandInEngine.Missing();

        public CameraRenderType renderType { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public bool renderShadows { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public bool renderPostProcessing { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public AntialiasingMode antialiasing { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public CameraOverrideOption requiresColorOption { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public CameraOverrideOption requiresDepthOption { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public bool requiresColorTexture { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public bool requiresDepthTexture { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
        public ScriptableRenderer scriptableRenderer => throw StandInEngine.Missing();
        public bool allowXRRendering { get => throw StandInEngine.Missing(); set => throw StandInEngine.Missing(); }
    }
}
