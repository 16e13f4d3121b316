using System;
using System.Text;
using UnityEngine;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// What is wrong with a water's inputs (<see cref="WaterSurface.problems"/>); the fatal ones turn every effect off.
    /// </summary>
    [Flags]
    public enum WaterProblems
    {
        /// <summary>Nothing is wrong.</summary>
        None = 0,
        /// <summary>No water material on the component or its MeshRenderer (fatal).</summary>
        MissingMaterial = 1 << 0,
        /// <summary>The size is zero, negative or not finite (fatal).</summary>
        ZeroSize = 1 << 1,
        /// <summary>The transform's position or rotation is not finite (fatal).</summary>
        InvalidTransform = 1 << 2,
        /// <summary>The water is not level: caustics are off (they model the sun straight above).</summary>
        NotHorizontal = 1 << 3,
        /// <summary>The material has no flow map: distortion is off.</summary>
        MissingFlowMap = 1 << 4,
        /// <summary>The material has no normal map: distortion is off.</summary>
        MissingNormalMap = 1 << 5,
        /// <summary>The render pipeline is not URP: the planar reflection falls back to the analytic one.</summary>
        PipelineNotUniversal = 1 << 6,
        /// <summary>
        /// Planar reflection is asked for without an enabled PlanarReflection: the analytic one runs instead.
        /// </summary>
        MissingPlanarReflection = 1 << 7,

        /// <summary>The problems that turn every effect off.</summary>
        Fatal = MissingMaterial | ZeroSize | InvalidTransform,
    }

    internal static class WaterValidation
    {
        // A water tilted more than this from world up is "not horizontal" (caustics assume a level ground).
        public const float HorizontalToleranceDegrees = 3f;

        public static bool IsValidSize(Vector2 size) => Finite.Is(size.x) && Finite.Is(size.y) && size.x > 0f && size.y > 0f;

        // A missing PlanarReflection is a problem only where the water would render the planar tier: the toggle
        // asks for Planar and the quality tier allows it (WaterEffects.TierReflection).
        public static WaterProblems Validate(bool hasMaterial, bool hasFlowMap, bool hasNormalMap, Vector2 size,
            Vector3 position, Vector3 up, bool universalPipeline, WaterQuality quality, ReflectionMode reflection,
            bool hasPlanarReflection)
        {
            var problems = WaterProblems.None;
            if (!hasMaterial) problems |= WaterProblems.MissingMaterial;
            else
            {
                if (!hasFlowMap) problems |= WaterProblems.MissingFlowMap;
                if (!hasNormalMap) problems |= WaterProblems.MissingNormalMap;
            }
            if (!IsValidSize(size)) problems |= WaterProblems.ZeroSize;
            float upLength = Finite.Is(up) ? up.magnitude : 0f;
            if (!Finite.Is(position) || upLength < 1e-6f) problems |= WaterProblems.InvalidTransform;
            else if (!PlanarReflectionMath.IsHorizontal(up, HorizontalToleranceDegrees)) problems |= WaterProblems.NotHorizontal;
            if (!universalPipeline) problems |= WaterProblems.PipelineNotUniversal;
            if (!hasPlanarReflection && WaterEffects.TierReflection(quality, reflection) == ReflectionMode.Planar)
                problems |= WaterProblems.MissingPlanarReflection;
            return problems;
        }

        // Edit Mode runs no PlanarReflection, so its absence is no problem there (WaterEffects.InEditMode).
        public static WaterProblems InEditMode(WaterProblems problems) => problems & ~WaterProblems.MissingPlanarReflection;

        // One line per problem: what is wrong and what the water does about it.
        public static string Describe(WaterProblems problems)
        {
            if (problems == WaterProblems.None) return string.Empty;
            var text = new StringBuilder();
            ProblemText.Append(text, problems, WaterProblems.MissingMaterial, "No water material: assign one on the WaterSurface or its MeshRenderer. The water is off.");
            ProblemText.Append(text, problems, WaterProblems.ZeroSize, "The water size must be positive in both directions. The water is off.");
            ProblemText.Append(text, problems, WaterProblems.InvalidTransform, "The water's position or rotation is not a number. The water is off.");
            ProblemText.Append(text, problems, WaterProblems.NotHorizontal, "The water plane is not horizontal (its up is not the world up). Caustics are off.");
            ProblemText.Append(text, problems, WaterProblems.MissingFlowMap, "The water material has no flow map (_FlowMap). Distortion and caustics are off.");
            ProblemText.Append(text, problems, WaterProblems.MissingNormalMap, "The water material has no normal map (_NormalMap). Distortion and caustics are off.");
            ProblemText.Append(text, problems, WaterProblems.PipelineNotUniversal, "The active render pipeline is not URP (Graphics settings). Planar reflection falls back to the analytic background.");
            ProblemText.Append(text, problems, WaterProblems.MissingPlanarReflection, "Reflection is Planar but no PlanarReflection is enabled on the water. It falls back to the analytic background.");
            return text.ToString();
        }
    }
}
