using System;
using UnityEngine;

namespace SailingPlus.ARWater.Tools.Preview
{
    // A camera as Unity's Camera exposes it to C# (OpenGL conventions) and what URP hands the shaders for it
    // on Vulkan. What is emulated, exactly:
    // - WorldToCamera = Camera.worldToCameraMatrix: right-handed view space, the camera looks down -z
    //   (Unity's transform with z negated: Scale(1, 1, -1) * inverse(TRS(position, rotation, 1))).
    // - Projection = Camera.projectionMatrix: OpenGL clip space (y up, z in [-w, w]), e.g. Matrix4x4.Frustum.
    // - GpuProjection = GL.GetGPUProjectionMatrix(Projection, renderIntoTexture: true) on Vulkan, where Unity
    //   defines UNITY_REVERSED_Z and UNITY_UV_STARTS_AT_TOP: z remapped to [0, 1] reversed (near 1, far 0:
    //   row 2 becomes 0.5 * row 3 - 0.5 * row 2) and y negated (row 1), because URP renders every camera
    //   into a render texture. UNITY_MATRIX_VP = GpuProjection * WorldToCamera.
    // - _ProjectionParams = (-1, near, far, 1 / far): x is -1 because that projection is flipped.
    // - Render textures keep Unity's cross-platform layout: texture v = 0 is the bottom of the view. Unity's
    //   Vulkan back end gets there from the flipped projection by its own y flip; the harness (row 0 = clip
    //   y -1 = v 0) does the same with a negative-height viewport (PreviewRenderer.BeginCameraPass). So
    //   screen UV = (clip.xy * (1, _ProjectionParams.x)) / 2w + 0.5, as ARWaterScreenPosition computes it,
    //   addresses the camera's own render textures (opaque texture, depth texture, reflection, feed) correctly.
    // - Culling: Unity's front faces are clockwise as the camera sees them. The y flip of the viewport
    //   mirrors the framebuffer, so pipelines wind front faces counter-clockwise in framebuffer terms, and
    //   clockwise under GL.invertCulling (the reflection camera).
    // - Depth: reversed Z, cleared to 0, ShaderLab's LEqual becomes GreaterEqual (Unity does the same).
    public sealed class UnityCamera
    {
        public UnityCamera(Vector3 position, Quaternion rotation, Matrix4x4 projection, float near, float far, int pixelWidth, int pixelHeight)
        {
            if (pixelWidth <= 0 || pixelHeight <= 0) throw new ArgumentOutOfRangeException(nameof(pixelWidth), $"camera size must be positive, got {pixelWidth}x{pixelHeight}");
            Position = position;
            Rotation = rotation;
            Projection = projection;
            Near = near;
            Far = far;
            PixelWidth = pixelWidth;
            PixelHeight = pixelHeight;
            WorldToCamera = Matrix4x4.Scale(new Vector3(1f, 1f, -1f)) * Matrix4x4.TRS(position, rotation, Vector3.one).inverse;
        }

        // A camera with explicit matrices (the mirrored reflection camera: Camera.worldToCameraMatrix and
        // projectionMatrix set by PlanarReflection), at a transform position for _WorldSpaceCameraPos.
        public UnityCamera(Matrix4x4 worldToCamera, Matrix4x4 projection, Vector3 position, float near, float far, int pixelWidth, int pixelHeight, bool invertCulling)
        {
            if (pixelWidth <= 0 || pixelHeight <= 0) throw new ArgumentOutOfRangeException(nameof(pixelWidth), $"camera size must be positive, got {pixelWidth}x{pixelHeight}");
            WorldToCamera = worldToCamera;
            Projection = projection;
            Position = position;
            Rotation = Quaternion.identity;
            Near = near;
            Far = far;
            PixelWidth = pixelWidth;
            PixelHeight = pixelHeight;
            InvertCulling = invertCulling;
        }

        public Vector3 Position { get; }
        public Quaternion Rotation { get; }
        public Matrix4x4 WorldToCamera { get; }
        public Matrix4x4 Projection { get; }
        public float Near { get; }
        public float Far { get; }
        public int PixelWidth { get; }
        public int PixelHeight { get; }
        public bool InvertCulling { get; }

        public float Aspect => (float)PixelWidth / PixelHeight;

        // Camera.fieldOfView of an off-centre frustum: the full vertical opening (top and bottom angles added).
        public float VerticalFieldOfView
        {
            get
            {
                Matrix4x4 inv = Projection.inverse;
                Vector3 top = inv.MultiplyPoint(new Vector3(0f, 1f, -1f)), bottom = inv.MultiplyPoint(new Vector3(0f, -1f, -1f));
                return (Mathf.Atan2(top.y, -top.z) - Mathf.Atan2(bottom.y, -bottom.z)) * Mathf.Rad2Deg;
            }
        }

        public Matrix4x4 GpuProjection => GetGpuProjectionMatrix(Projection, true);

        public Matrix4x4 ViewProjection => GpuProjection * WorldToCamera;

        public Vector4 ProjectionParams => new Vector4(-1f, Near, Far, 1f / Far);

        // _ZBufferParams under reversed Z (Unity's UNITY_REVERSED_Z): (-1 + far/near, 1, x/far, 1/far), so
        // LinearEyeDepth(d) = 1 / (z * d + w) gives near at d = 1 and far at d = 0.
        public Vector4 ZBufferParams
        {
            get
            {
                float x = -1f + Far / Near;
                return new Vector4(x, 1f, x / Far, 1f / Far);
            }
        }

        public Vector4 ScreenParams => new Vector4(PixelWidth, PixelHeight, 1f + 1f / PixelWidth, 1f + 1f / PixelHeight);

        // GL.GetGPUProjectionMatrix on Vulkan (UNITY_REVERSED_Z, UNITY_UV_STARTS_AT_TOP).
        public static Matrix4x4 GetGpuProjectionMatrix(Matrix4x4 projection, bool renderIntoTexture)
        {
            Matrix4x4 m = projection;
            for (int c = 0; c < 4; c++)
            {
                m[2, c] = 0.5f * projection[3, c] - 0.5f * projection[2, c];
                if (renderIntoTexture) m[1, c] = -projection[1, c];
            }
            return m;
        }

        // _Time as Unity sets it: (t / 20, t, 2t, 3t).
        public static Vector4 TimeParams(double time) => new Vector4((float)(time / 20.0), (float)time, (float)(time * 2.0), (float)(time * 3.0));

        // The phone camera: an AR-like off-centre frustum (ARCore's principal point is never exactly centred).
        // verticalFov in degrees; principalOffset shifts the image centre by that fraction of the half-size.
        public static Matrix4x4 ArProjection(float verticalFov, float aspect, Vector2 principalOffset, float near, float far)
        {
            float top = near * Mathf.Tan(0.5f * verticalFov * Mathf.Deg2Rad);
            float right = top * aspect;
            float dx = principalOffset.x * right, dy = principalOffset.y * top;
            return Matrix4x4.Frustum(-right + dx, right + dx, -top + dy, top + dy, near, far);
        }

        // Where a world point lands in the final image (pixels, row 0 at the top), or null behind the camera.
        public Vector2? WorldToImagePixel(Vector3 world)
        {
            Vector4 clip = Projection * (WorldToCamera * new Vector4(world.x, world.y, world.z, 1f));
            if (clip.w <= 1e-6f) return null;
            float x = (clip.x / clip.w * 0.5f + 0.5f) * PixelWidth;
            float y = (0.5f - clip.y / clip.w * 0.5f) * PixelHeight;
            return new Vector2(x, y);
        }
    }
}
