using UnityEngine;

namespace SailingPlus.ARWater
{
    // The drift of the ripples' pattern as Flow.hlsl moves it: flow * _FlowStrength * _FlowSpeed metres a second.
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
