using UnityEngine;

namespace SailingPlus.ARWater
{
    // Where the caustics quad goes (paper 3.2.3: a plane "on the same level as the ground"). In AR the water lies
    // on the detected plane (a table top, the floor), so the real ground is at the water's own level: a quad
    // `depth` under it would hang below the table with nothing to hide it and show beyond the water's near edge.
    // The quad sits just under the surface instead; the depth only feeds the shader's sun-map lookup
    // (_CausticsDepth), as if the ground lay that deep.
    //
    // Degenerate input never gives NaN: a zero/NaN waterUp is taken as world up, a NaN position as the origin,
    // a NaN or negative depth as 0.
    internal static class CausticsPlacement
    {
        // How far under the surface the quad lies, world units: below the water it is seen through, yet too
        // close to it for any parallax between the two to show.
        public const float SurfaceOffset = 0.005F;

        // The quad's position for a water at waterPosition facing waterUp: SurfaceOffset under the surface.
        public static Vector3 PlanePosition(Vector3 waterPosition, Vector3 waterUp)
        {
            Vector3 up = Finite.TryNormalize(waterUp, out Vector3 unit) ? unit : Vector3.up;
            return Finite.Or(waterPosition, Vector3.zero) - up * SurfaceOffset;
        }

        // The quad mesh's size in the caustics plane's local units, so that it covers the water's world size
        // (WaterSurface.worldSize) whatever the plane's parent: per axis world size / |lossyScale| (x, z). A zero or
        // non-finite scale axis counts as 1; a non-finite size as 0 (an empty quad, never NaN vertices).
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

        // The queue the quad renders in for a camera at this depth level: its material's (Caustics.shader: AlphaTest,
        // after the virtual opaques, which then hide it by the depth test) without the real world's depth; with it in
        // the depth buffer, just before the virtual opaques (Geometry - 1, after AR Foundation's background), so its
        // depth test, pulled towards the camera, meets the real ground alone and a virtual object drawn after it
        // covers its light (else the light would fall on a boat's hull within the pulled band). Both queues are
        // opaque ones: URP's opaque texture holds the light either way.
        public const int BeforeOpaquesQueue = 2000 - 1;   // RenderQueue.Geometry - 1

        public static int DrawQueue(EnvironmentDepthLevel level, int materialQueue)
            => level == EnvironmentDepthLevel.None ? materialQueue : Mathf.Min(materialQueue, BeforeOpaquesQueue);
    }
}
