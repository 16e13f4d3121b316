using UnityEngine;

namespace SailingPlus.ARWater
{
    // The global _ARWaterCameraFeedTex and who owns it. ARCameraFeed (AR assembly) publishes its copy each
    // frame; the water reads isAvailable to choose its refraction source without depending on AR Foundation.
    internal static class CameraFeedTexture
    {
        static Texture s_Current;

        public static Texture current => s_Current;

        // Play Mode entered without a domain reload keeps statics: the last session's copy is destroyed.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            s_Current = null;
            Shader.SetGlobalTexture(ShaderIDs.CameraFeedTex, null);
        }

        // Unity's null check also covers a texture destroyed without being withdrawn.
        public static bool isAvailable => s_Current != null;

        public static void Publish(Texture texture)
        {
            s_Current = texture;
            Shader.SetGlobalTexture(ShaderIDs.CameraFeedTex, texture);
        }

        // Only the owner of the current texture withdraws it; shaders then sample black, not a released texture.
        public static void Withdraw(Texture texture)
        {
            if (s_Current != texture) return;
            s_Current = null;
            Shader.SetGlobalTexture(ShaderIDs.CameraFeedTex, Texture2D.blackTexture);
        }
    }
}
