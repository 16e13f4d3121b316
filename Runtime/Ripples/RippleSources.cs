using UnityEngine;

namespace SailingPlus.ARWater
{
    // Where a ripple source or a drop lands on the simulation grid, and how much it adds: what WaterRipples batches
    // into the Sources pass, one float4 per source (centre x and y in cells, radius in cells, height in millimetres).
    internal static class RippleSources
    {
        // The distance moved in a frame, 0 past teleportDistance (a boat placed anew makes no wave) or when not finite.
        public static float Travelled(Vector3 from, Vector3 to, float teleportDistance)
        {
            float d = Vector3.Distance(from, to);
            return Finite.Is(d) && d <= teleportDistance ? d : 0f;
        }

        // Cell centres at uv * resolution - 0.5; false beyond reach of the plane or when the patch misses the water.
        public static bool TryCell(Vector3 point, Vector3 centre, Vector3 right, Vector3 forward, Vector3 up, Vector2 worldSize,
            Vector2Int resolution, float reach, float radius, out Vector2 cell)
        {
            cell = default;
            if (!Finite.Is(point) || !(worldSize.x > 0f) || !(worldSize.y > 0f)) return false;
            Vector3 d = point - centre;
            float x = Vector3.Dot(d, right), z = Vector3.Dot(d, forward), y = Vector3.Dot(d, up);
            if (!(Mathf.Abs(y) <= reach)) return false;
            if (Mathf.Abs(x) > 0.5f * worldSize.x + radius || Mathf.Abs(z) > 0.5f * worldSize.y + radius) return false;
            cell = new Vector2((x / worldSize.x + 0.5f) * resolution.x - 0.5f, (z / worldSize.y + 0.5f) * resolution.y - 0.5f);
            return true;
        }

        // The Sources pass's float4 for a patch of `radius` world units raising the surface by `height` millimetres
        // at its centre (negative: pushed down). The radius is at least one cell, so every source reaches a cell.
        public static Vector4 Source(Vector2 cell, float radius, Vector2 cellSize, float height)
        {
            float size = 0.5f * (cellSize.x + cellSize.y);
            float cells = size > 0f ? Mathf.Max(1f, Finite.Or(radius, 0f) / size) : 1f;
            return new Vector4(cell.x, cell.y, cells, Finite.Or(height, 0f));
        }

        // A moving source's height this frame: pushed down by strength millimetres per metre travelled.
        public static float WakeHeight(float strength, float travelled) => -Mathf.Max(0f, Finite.Or(strength, 0f)) * Mathf.Max(0f, Finite.Or(travelled, 0f));
    }
}
