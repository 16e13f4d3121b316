using UnityEngine;

namespace SailingPlus.ARWater
{
    // The real world's depth image as shader globals (ARWaterDepth publishes it); withdrawn, Params.x = 0 changes
    // nothing.
    internal static class EnvironmentDepthImage
    {
        static Object s_Owner;
        static Texture s_Texture;

        // Play Mode entered without a domain reload keeps statics: the last session's image is gone.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            s_Owner = null;
            s_Texture = null;
            Clear();
        }

        // Unity's null check: an owner or image destroyed without withdrawing no longer counts.
        public static bool isAvailable => s_Owner != null && s_Texture != null;

        public static Texture current => isAvailable ? s_Texture : null;

        // False, and withdrawn, for no image or a display transform that maps the screen to no image.
        public static bool Publish(Object owner, Texture depthImage, Matrix4x4 displayMatrix, float forwardScale)
        {
            if (owner == null) return false;
            if (depthImage == null || !TryDisplayUVRows(displayMatrix, out Vector4 rowU, out Vector4 rowV))
            {
                Withdraw(owner);
                return false;
            }
            s_Owner = owner;
            s_Texture = depthImage;
            Shader.SetGlobalTexture(ShaderIDs.EnvironmentDepthTex, depthImage);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthU, rowU);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthV, rowV);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthParams, new Vector4(1f, DepthScale(forwardScale), 0f, 0f));
            return true;
        }

        // Withdrawn, the globals hold black, not a texture AR Foundation may destroy.
        public static void Withdraw(Object owner)
        {
            if (owner == null || !ReferenceEquals(s_Owner, owner)) return;
            s_Owner = null;
            s_Texture = null;
            Clear();
        }

        static void Clear()
        {
            Shader.SetGlobalTexture(ShaderIDs.EnvironmentDepthTex, Texture2D.blackTexture);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthU, Vector4.zero);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthV, Vector4.zero);
            Shader.SetGlobalVector(ShaderIDs.EnvironmentDepthParams, Vector4.zero);
        }

        // The display transform's rows as ARCore applies (u, v, 1, 0) * M (ARCoreBackground.shader, ARCore XR Plugin
        // 6.0.7).
        public static bool TryDisplayUVRows(Matrix4x4 display, out Vector4 rowU, out Vector4 rowV)
        {
            rowU = new Vector4(display.m00, display.m10, display.m20, 0f);
            rowV = new Vector4(display.m01, display.m11, display.m21, 0f);
            bool finite = Finite.Is(rowU) && Finite.Is(rowV);
            float determinant = rowU.x * rowV.y - rowU.y * rowV.x;
            if (finite && Finite.Is(determinant) && Mathf.Abs(determinant) > 1e-6f) return true;
            rowU = Vector4.zero;
            rowV = Vector4.zero;
            return false;
        }

        // ARWaterEnvironmentDepthUV (WaterDepth.hlsl) in C#: the depth image's UV of a screen UV.
        public static Vector2 DepthUV(Vector2 screenUV, Vector4 rowU, Vector4 rowV)
            => new Vector2(screenUV.x * rowU.x + screenUV.y * rowU.y + rowU.z, screenUV.x * rowV.x + screenUV.y * rowV.y + rowV.z);

        // The camera's forward scale, as ARCameraBackground computes _UnityCameraForwardScale (AR Foundation 6.0.8).
        public static float ForwardScale(Matrix4x4 cameraLocalToWorld) => ((Vector3)cameraLocalToWorld.GetColumn(2)).magnitude;

        // ARCore's background: scale > 0 ? scale * d : d.
        public static float DepthScale(float forwardScale) => Finite.Is(forwardScale) && forwardScale > 0f ? forwardScale : 1f;
    }
}
