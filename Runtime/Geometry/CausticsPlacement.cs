using UnityEngine;

namespace SailingPlus.ARWater
{
    // The caustics quad lies just under the water, on the real ground an AR water stands on; depth only feeds the sun
    // map.
    internal static class CausticsPlacement
    {
        // Under the water it is seen through, too close to it for parallax to show.
        public const float SurfaceOffset = 0.005F;

        // The quad's position for a water at waterPosition facing waterUp: SurfaceOffset under the surface.
        public static Vector3 PlanePosition(Vector3 waterPosition, Vector3 waterUp)
        {
            Vector3 up = Finite.TryNormalize(waterUp, out Vector3 unit) ? unit : Vector3.up;
            return Finite.Or(waterPosition, Vector3.zero) - up * SurfaceOffset;
        }

        // Covers the water's world size whatever the parent's scale; bad scale counts as 1, a bad size as 0 (never
        // NaN).
        public static Vector2 MeshSize(Vector2 waterWorldSize, Vector3 planeLossyScale)
            => new Vector2(LocalLength(waterWorldSize.x, planeLossyScale.x), LocalLength(waterWorldSize.y, planeLossyScale.z));

        static float LocalLength(float worldLength, float scale)
        {
            if (!Finite.Is(worldLength)) return 0F;
            float s = Mathf.Abs(scale);
            return Finite.Is(s) && s > 1e-6F ? Mathf.Abs(worldLength) / s : Mathf.Abs(worldLength);
        }

        // The depth the sun-map lookup uses (_CausticsDepth): the requested one, NaN/infinite or negative as 0.
        public static float LookupDepth(float depth) => Finite.Is(depth) && depth > 0F ? depth : 0F;

        // With real depth in the depth buffer, Geometry - 1: its pulled depth test meets the real ground alone
        // (Tools~/DESIGN.md).
        public const int BeforeOpaquesQueue = 2000 - 1;   // RenderQueue.Geometry - 1

        public static int DrawQueue(EnvironmentDepthLevel level, int materialQueue)
            => level == EnvironmentDepthLevel.None ? materialQueue : Mathf.Min(materialQueue, BeforeOpaquesQueue);
    }
}
