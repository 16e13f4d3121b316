using System;

namespace SailingPlus.ARWater
{
    /// <summary>What the quality governor did after a frame.</summary>
    public enum GovernorAction
    {
        /// <summary>Kept the tier.</summary>
        Hold = 0,
        /// <summary>Stepped the tier down: frames ran over budget.</summary>
        StepDown = 1,
        /// <summary>Stepped the tier up: there was headroom.</summary>
        StepUp = 2,
    }

    /// <summary>The quality governor's thresholds, in frames and milliseconds (its inspector fields).</summary>
    public struct GovernorSettings
    {
        /// <summary>The frame time to keep: 33.3 ms for the AR camera's 30 fps.</summary>
        public float budgetMs;
        /// <summary>
        /// Step down when the window's median exceeds budget * (1 + overBudget): a capped frame jitters around the
        /// budget.
        /// </summary>
        public float overBudget;
        /// <summary>
        /// Step up only when the median is below budget * headroom: the band between is where nothing changes.
        /// </summary>
        public float headroom;
        /// <summary>
        /// Frames whose median decides; the window restarts at every change, so a tier is judged on its own frames.
        /// </summary>
        public int windowFrames;
        /// <summary>Frames in a tier before stepping up (doubled for each failed try of the tier above).</summary>
        public int upHoldFrames;
        /// <summary>A step down within this many frames of a step up marks that step up as failed.</summary>
        public int probationFrames;

        /// <summary>The default budget: 33.3 ms, the AR camera's 30 fps.</summary>
        public const float DefaultBudgetMs = 1000f / 30f;
        /// <summary>The most times the hold before a step up doubles (16 times the Up Hold Frames).</summary>
        public const int MaximumBackoff = 4;
        /// <summary>The longest window, frames.</summary>
        public const int MaximumWindowFrames = 600;

        /// <summary>The governor's defaults (the component's).</summary>
        public static GovernorSettings Default => new GovernorSettings

        {
            budgetMs = DefaultBudgetMs,
            overBudget = 0.05f,
            headroom = 0.75f,
            windowFrames = 30,
            upHoldFrames = 150,
            probationFrames = 90,
        };
    }

    // The governor's memory between frames: a value type, so a decision is a pure function of it.
    internal struct GovernorState
    {
        public WaterQuality tier;
        // Frames since the last change (saturating).
        public int framesInTier;
        // The last change was a step up still within its probation.
        public bool probing;
        // Failed step ups into Medium and into High.
        public int failedMedium;
        public int failedHigh;

        public static GovernorState Start(WaterQuality tier) => new GovernorState { tier = GovernorRules.Clamp(tier) };

        public int Failures(WaterQuality t) => t == WaterQuality.High ? failedHigh : t == WaterQuality.Medium ? failedMedium : 0;
    }

    // Every decision of WaterQualityGovernor, with explicit inputs and no engine calls (tested on scripted traces).
    internal static class GovernorRules
    {
        public static WaterQuality Clamp(WaterQuality tier)
            => tier < WaterQuality.Low ? WaterQuality.Low : tier > WaterQuality.High ? WaterQuality.High : tier;

        // Bad settings take the default budget or are clamped; the problem, if any, for a one-time message.
        public static GovernorSettings Sanitize(GovernorSettings s, out string problem)
        {
            GovernorSettings d = GovernorSettings.Default;
            problem = null;
            if (!(s.budgetMs > 0f) || float.IsInfinity(s.budgetMs))
            {
                problem = "The frame budget must be a positive number of milliseconds; using " + d.budgetMs.ToString("F1") + " ms.";
                s.budgetMs = d.budgetMs;
            }
            s.overBudget = Finite(s.overBudget, d.overBudget, 0f, 10f);
            s.headroom = Finite(s.headroom, d.headroom, 0f, 1f);
            s.windowFrames = Math.Max(1, Math.Min(s.windowFrames, GovernorSettings.MaximumWindowFrames));
            s.upHoldFrames = Math.Max(s.windowFrames, s.upHoldFrames);
            s.probationFrames = Math.Max(0, s.probationFrames);
            return s;
        }

        static float Finite(float v, float fallback, float min, float max)
            => float.IsNaN(v) || float.IsInfinity(v) ? fallback : Math.Max(min, Math.Min(max, v));

        // The busiest of main thread, render thread and GPU (FrameTimingManager) shows headroom under the 30 fps cap;
        // the frame
        // interval shows only overload. NaN for nothing usable.
        public static float FrameCostMs(bool hasTimings, double mainThreadMs, double presentWaitMs, double renderThreadMs,
            double gpuMs, float unscaledDeltaTime)
        {
            if (hasTimings)
            {
                double main = Usable(mainThreadMs) ? mainThreadMs - (Usable(presentWaitMs) ? presentWaitMs : 0.0) : 0.0;
                double cost = Math.Max(main, Math.Max(Usable(renderThreadMs) ? renderThreadMs : 0.0, Usable(gpuMs) ? gpuMs : 0.0));
                if (cost > 0.0) return (float)cost;
            }
            return unscaledDeltaTime > 0f && !float.IsInfinity(unscaledDeltaTime) ? unscaledDeltaTime * 1000f : float.NaN;
        }

        static bool Usable(double ms) => ms > 0.0 && !double.IsInfinity(ms);

        // NaN when count is 0; no allocation.
        public static float Median(float[] values, int count, float[] scratch)
        {
            if (count <= 0) return float.NaN;
            Array.Copy(values, scratch, count);
            // Insertion sort: windows are tens of frames, and it allocates nothing (Array.Sort may box comparers on
            // Mono).
            for (int i = 1; i < count; i++)
            {
                float v = scratch[i];
                int j = i - 1;
                while (j >= 0 && scratch[j] > v)
                {
                    scratch[j + 1] = scratch[j];
                    j--;
                }
                scratch[j + 1] = v;
            }
            int mid = count / 2;
            return (count & 1) == 1 ? scratch[mid] : 0.5f * (scratch[mid - 1] + scratch[mid]);
        }

        // Frames a tier must have run before stepping up into `target`: the hold, doubled per failed try of the target.
        public static int UpHoldFrames(GovernorSettings s, GovernorState state, WaterQuality target)
        {
            int failures = Math.Min(state.Failures(target), GovernorSettings.MaximumBackoff);
            return s.upHoldFrames << failures;
        }

        // The decision after a frame, never above ceiling (the tier the user chose).
        public static GovernorAction Decide(GovernorSettings s, GovernorState state, WaterQuality ceiling, float median, int windowCount)
        {
            if (windowCount < s.windowFrames || float.IsNaN(median)) return GovernorAction.Hold;
            if (median > s.budgetMs * (1f + s.overBudget) && state.tier > WaterQuality.Low) return GovernorAction.StepDown;
            if (median < s.budgetMs * s.headroom && state.tier < ceiling
                && state.framesInTier >= UpHoldFrames(s, state, state.tier + 1))
                return GovernorAction.StepUp;
            return GovernorAction.Hold;
        }

        // The state after the action; a step down during a step up's probation counts as a failure of that tier.
        public static GovernorState Apply(GovernorSettings s, GovernorState state, GovernorAction action)
        {
            switch (action)
            {
                case GovernorAction.StepDown:
                    if (state.probing && state.framesInTier <= s.probationFrames)
                    {
                        if (state.tier == WaterQuality.High) state.failedHigh = Math.Min(state.failedHigh + 1, GovernorSettings.MaximumBackoff);
                        else if (state.tier == WaterQuality.Medium) state.failedMedium = Math.Min(state.failedMedium + 1, GovernorSettings.MaximumBackoff);
                    }
                    state.tier = Clamp(state.tier - 1);
                    state.framesInTier = 0;
                    state.probing = false;
                    return state;
                case GovernorAction.StepUp:
                    state.tier = Clamp(state.tier + 1);
                    state.framesInTier = 0;
                    state.probing = true;
                    return state;
                default:
                    if (state.framesInTier < int.MaxValue) state.framesInTier++;
                    if (state.probing && state.framesInTier > s.probationFrames) state.probing = false;
                    return state;
            }
        }
    }
}
