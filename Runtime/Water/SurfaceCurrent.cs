using UnityEngine;

namespace SailingPlus.ARWater
{
    // The current the water's ripples drift with (Flow.hlsl): the normal map is sampled at
    // (uv - flow * progress) * tiling, uv in metres, progress advancing _FlowSpeed cycles a second, so its pattern moves
    // at flow * _FlowSpeed metres a second, flow = the flow map's decoded RG times _FlowStrength (the UV jump between
    // cycles is hidden by the blend and is no drift). In the water's local axes: x along mesh u, y along mesh v (z).
    internal static class SurfaceCurrent
    {
        public static Vector2 FromFlowSample(Color flowSample, float flowStrength, float flowSpeed)
        {
            if (!Finite.Is(flowStrength) || !Finite.Is(flowSpeed)) return Vector2.zero;
            // ARWaterDecodeFlow: stored in [0, 1], the flow in [-1, 1].
            return new Vector2(flowSample.r * 2f - 1f, flowSample.g * 2f - 1f) * (flowStrength * flowSpeed);
        }

        // The mesh UV (QuadMesh.Horizontal: (0, 0) at (-x/2, -z/2)) of a point in the water's local space.
        public static Vector2 MeshUV(Vector3 localPoint, Vector2 size)
            => new Vector2(localPoint.x / size.x + 0.5f, localPoint.z / size.y + 0.5f);
    }
}
