using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// The coefficients of one simulation step (RippleSimulation.Coefficients): what the shader's Step pass gets.
    /// </summary>
    public readonly struct RippleCoefficients
    {
        /// <summary>
        /// (c dt / dx)^2 and (c dt / dz)^2: the Laplacian's weights along the texture's x (water local X) and y (local
        /// Z).
        /// </summary>
        public readonly float kx, kz;
        /// <summary>
        /// Damping per step inside (a = damping rate * dt) and on the edge cells (a plus the edge loss).
        /// </summary>
        public readonly float damping, edgeDamping;
        /// <summary>The wave speed after the stability clamp, metres per second.</summary>
        public readonly float waveSpeed;

        /// <summary>The coefficients as given.</summary>
        /// <param name="kx">(c dt / dx)^2.</param>
        /// <param name="kz">(c dt / dz)^2.</param>
        /// <param name="damping">Damping per step inside.</param>
        /// <param name="edgeDamping">Damping per step on the edge cells.</param>
        /// <param name="waveSpeed">The wave speed after the stability clamp, metres per second.</param>
        public RippleCoefficients(float kx, float kz, float damping, float edgeDamping, float waveSpeed)

        {
            this.kx = kx;
            this.kz = kz;
            this.damping = damping;
            this.edgeDamping = edgeDamping;
            this.waveSpeed = waveSpeed;
        }
    }

    // The damped 2D wave equation, explicit leapfrog: the reference the GPU's RipplesStep.hlsl matches (parity tests on
    // lavapipe); the scheme and its stability bound: Tools~/DESIGN.md ("RippleSimulation").
    internal static class RippleSimulation
    {
        // kx + kz is kept at or below this (the limit is 1; the margin covers half-float storage rounding).
        public const float MaximumCourant = 0.98f;

        // The largest edge loss: a = 2 on the edge cells forgets their velocity each step (the most one cell absorbs).
        public const float MaximumEdgeLoss = 1f;

        // The grid's size and cells are limited so that a mistyped cell size cannot allocate a huge texture.
        public const int MinimumResolution = 8;
        public const int MaximumResolution = 1024;

        // Cells per axis, within [MinimumResolution, MaximumResolution] (past that the cells grow); bad input: the
        // smallest grid.
        public static Vector2Int Resolution(Vector2 worldSize, float cellSize)
        {
            return new Vector2Int(Cells(worldSize.x, cellSize), Cells(worldSize.y, cellSize));
        }

        // Rebuilds only past a quarter more or less per axis, so a pinch does not clear the textures every frame.
        public static bool NeedsNewGrid(Vector2Int current, Vector2Int wanted)
        {
            if (current.x <= 0 || current.y <= 0) return true;
            return Off(current.x, wanted.x) || Off(current.y, wanted.y);
        }

        static bool Off(int current, int wanted) => wanted > current * 1.25f || wanted < current * 0.8f;

        static int Cells(float extent, float cellSize)
        {
            if (!Finite.Is(extent) || !Finite.Is(cellSize) || extent <= 0f || cellSize <= 0f) return MinimumResolution;
            double cells = Math.Round((double)extent / cellSize);
            return (int)Math.Max(MinimumResolution, Math.Min(MaximumResolution, cells));
        }

        // The fastest wave the grid carries stably at this step length: c dt sqrt(1/dx^2 + 1/dz^2) =
        // sqrt(MaximumCourant).
        public static float MaximumWaveSpeed(float stepLength, Vector2 cell)
        {
            if (!(stepLength > 0f) || !(cell.x > 0f) || !(cell.y > 0f)) return 0f;
            double inverse = Math.Sqrt(1.0 / ((double)cell.x * cell.x) + 1.0 / ((double)cell.y * cell.y));
            return (float)(Math.Sqrt(MaximumCourant) / (stepLength * inverse));
        }

        // Clamped to stability (wave speed, damping >= 0, edge loss in [0, MaximumEdgeLoss]); non-finite input counts
        // as 0.
        public static RippleCoefficients Coefficients(float waveSpeed, float dampingRate, float edgeLoss, float stepLength, Vector2 cell)
        {
            float speed = Mathf.Clamp(Finite.Or(waveSpeed, 0f), 0f, MaximumWaveSpeed(stepLength, cell));
            float dt = Finite.Or(stepLength, 0f);
            float kx = cell.x > 0f ? Square(speed * dt / cell.x) : 0f;
            float kz = cell.y > 0f ? Square(speed * dt / cell.y) : 0f;
            float a = Mathf.Max(0f, Finite.Or(dampingRate, 0f)) * dt;
            float edge = a + 2f * Mathf.Clamp(Finite.Or(edgeLoss, 0f), 0f, MaximumEdgeLoss);
            return new RippleCoefficients(kx, kz, a, edge, speed);
        }

        static float Square(float x) => x * x;

        // One cell's next height, operation for operation as ARWaterRippleStep (RipplesStep.hlsl).
        public static float Step(float h, float previous, float left, float right, float down, float up, float kx, float kz, float a)
        {
            float laplacian = kx * (left + right - 2f * h) + kz * (down + up - 2f * h);
            return h + ((1f - 0.5f * a) * (h - previous) + laplacian) / (1f + 0.5f * a);
        }

        // Whether a cell lies on the grid's outer ring (ARWaterRippleIsEdge).
        public static bool IsEdge(int x, int y, int width, int height) => x <= 0 || y <= 0 || x >= width - 1 || y >= height - 1;

        // A cos^2 bump (no kink for the Laplacian to ring on), as ARWaterRippleSourceWeight; centre and radius in
        // cells.
        public static float SourceWeight(float cellX, float cellY, float centreX, float centreY, float radius)
        {
            float dx = cellX - centreX, dy = cellY - centreY;
            float d = (float)Math.Sqrt(dx * dx + dy * dy) / Mathf.Max(radius, 1e-3f);
            float c = 0.5f + 0.5f * (float)Math.Cos(Math.PI * Mathf.Min(d, 1f));
            return c;
        }

        // The slope of the heights (per cell of each axis; the shader scales it to world units): central differences.
        public static Vector2 Gradient(float left, float right, float down, float up) => new Vector2(0.5f * (right - left), 0.5f * (up - down));

        // The GPU's Step pass; edge cells mirror their own height (reflecting edges) and take edgeDamping.
        public static void Step(float[] current, float[] previous, float[] next, int width, int height, in RippleCoefficients k)
        {
            for (int y = 0; y < height; y++)
            {
                for (int x = 0; x < width; x++)
                {
                    int i = y * width + x;
                    float h = current[i];
                    float left = current[y * width + Math.Max(x - 1, 0)];
                    float right = current[y * width + Math.Min(x + 1, width - 1)];
                    float down = current[Math.Max(y - 1, 0) * width + x];
                    float up = current[Math.Min(y + 1, height - 1) * width + x];
                    float a = IsEdge(x, y, width, height) ? k.edgeDamping : k.damping;
                    next[i] = Step(h, previous[i], left, right, down, up, k.kx, k.kz, a);
                }
            }
        }

        // Added to now and a step ago alike: it displaces the surface without a velocity (a drop's ring starts at
        // rest).
        public static void AddSource(float[] current, float[] previous, int width, int height, Vector4 source)
        {
            for (int y = 0; y < height; y++)
            {
                for (int x = 0; x < width; x++)
                {
                    float w = SourceWeight(x, y, source.x, source.y, source.z) * source.w;
                    current[y * width + x] += w;
                    previous[y * width + x] += w;
                }
            }
        }

        // The energy an undamped step conserves (Tools~/DESIGN.md), for the stability tests.
        public static double Energy(float[] current, float[] next, int width, int height, in RippleCoefficients k)
        {
            double kinetic = 0.0, potential = 0.0;
            for (int y = 0; y < height; y++)
            {
                for (int x = 0; x < width; x++)
                {
                    int i = y * width + x;
                    double v = (double)next[i] - current[i];
                    kinetic += v * v;
                    if (x + 1 < width) potential += k.kx * ((double)next[i + 1] - next[i]) * ((double)current[i + 1] - current[i]);
                    if (y + 1 < height) potential += k.kz * ((double)next[i + width] - next[i]) * ((double)current[i + width] - current[i]);
                }
            }
            return kinetic + potential;
        }

        // Whole fixed steps due by time, the same at any frame rate; after a long hitch the backlog is skipped.
        public static int DueSteps(double time, double rate, long done, int maximumSteps, out long skipped)
        {
            skipped = 0;
            if (!Finite.Is(time) || !(rate > 0.0) || time < 0.0) return 0;
            long due = (long)Math.Floor(time * rate + 1e-4) - done;
            if (due <= 0) return 0;
            if (due > maximumSteps)
            {
                skipped = due - maximumSteps;
                return maximumSteps;
            }
            return (int)due;
        }
    }
}
