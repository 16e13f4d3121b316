using UnityEngine;

namespace SailingPlus.ARWater
{
    // The real world's depth image as shader globals (Tools~/DESIGN.md, "Depth tier"): ARWaterDepth (AR assembly)
    // publishes the AROcclusionManager's environment depth texture with the camera background's display transform
    // every frame its camera renders at the DepthTexture level, so the water can tell the real world's depth from
    // the virtual objects' in URP's depth texture and never draws over a virtual object in front of it. One owner
    // at a time (the AR camera's); withdrawn, the shaders read Params.x = 0 and change nothing.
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

        // Publishes the image for this frame, replacing another owner's. False (and withdrawn, if this owner had
        // published) for no image or a display transform that maps the screen to no image (not finite, degenerate).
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

        // Only the owner withdraws; the globals then hold nothing (black, Params 0), not a texture AR Foundation
        // may destroy.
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

        // The display transform as ARCore's background shader applies it to its quad's UV, (u, v, 1, 0) * M (a row
        // vector: ARCoreBackground.shader, ARCore XR Plugin 6.0.7; AR Foundation hands the matrix over as
        // _UnityDisplayTransform): depth-image u = dot((u, v, 1), rowU.xyz), v = dot((u, v, 1), rowV.xyz), so
        // rowU = (m00, m10, m20, 0) and rowV = (m01, m11, m21, 0). False where a row is not finite or the map is
        // degenerate (an unset matrix reads as zero).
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

        // How much farther than with unit scale things are from the camera: the length of its localToWorld's forward
        // column, as AR Foundation's ARCameraBackground computes _UnityCameraForwardScale (6.0.8,
        // OnOcclusionFrameReceived), which ARCore's background multiplies the depth image by.
        public static float ForwardScale(Matrix4x4 cameraLocalToWorld) => ((Vector3)cameraLocalToWorld.GetColumn(2)).magnitude;

        // The factor the shader multiplies the depth image by: the forward scale where it is positive (ARCore's
        // background: `scale > 0 ? scale * d : d`), else 1.
        public static float DepthScale(float forwardScale) => Finite.Is(forwardScale) && forwardScale > 0f ? forwardScale : 1f;
    }
}
