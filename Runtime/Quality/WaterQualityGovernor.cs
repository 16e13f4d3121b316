using System.Globalization;
using UnityEngine;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// Keeps the frame within its budget by stepping a water's quality tier down when frames run long and back up,
    /// never above the tier chosen on the water, when there is clear headroom.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Sailing+/AR Water/Water Quality Governor")]
    public sealed partial class WaterQualityGovernor : MonoBehaviour
    {
        /// <summary>The tier the governor keeps the water at (the water's own while it has not stepped).</summary>
        public WaterQuality tier => _governor != null ? _governor.state.tier : WaterQuality.High;

        /// <summary>The tier the user chose: the governor never goes above it.</summary>
        public WaterQuality ceiling => _governor != null ? _governor.ceiling : WaterQuality.High;

        /// <summary>What the governor did after the last frame.</summary>
        public GovernorAction lastAction => _lastAction;

        /// <summary>Raised when the governor steps the water's tier (after it set WaterSurface.quality).</summary>
        public event System.Action<WaterQualityGovernor> tierChanged;

        /// <summary>Median frame cost (ms) of the current window; NaN until the window is full.</summary>
        public float median => _governor != null ? _governor.median : float.NaN;

        /// <summary>
        /// Whether the last frame's cost came from FrameTimingManager rather than the frame interval.
        /// </summary>
        public bool usesFrameTimings => _hadTimings;

        FrameBudgetGovernor _governor;
        readonly FrameTiming[] _timings = new FrameTiming[1];
        GovernorAction _lastAction;
        bool _hadTimings;
        bool _settingsDirty = true;
        bool _restart = true;
        WaterSurface _governed;
        ProblemReport _setupReport;
        ProblemReport _settingsReport;

        void OnEnable()
        {
            _settingsDirty = true;
            _restart = true;
        }

        void OnDisable()
        {
            // The tier belongs to the user again.
            if (_governed != null && _governor != null && _governed.quality != _governor.ceiling) _governed.quality = _governor.ceiling;
            _governed = null;
            _lastAction = GovernorAction.Hold;
            _setupReport.Reset();
            _settingsReport.Reset();
        }

        void Update()
        {
            if (_setupReport.Changed(_water != null ? 0 : 1))
                _setupReport.Report(_water != null ? 0 : 1, _water != null ? null : "No WaterSurface is assigned: the governor does nothing.", this);
            if (_water == null) return;

            if (_governor == null) _governor = new FrameBudgetGovernor(Settings());
            else if (_settingsDirty) _governor.settings = Settings();
            if (_settingsDirty)
            {
                _settingsDirty = false;
                string problem = _governor.settingsProblem;
                if (_settingsReport.Changed(problem != null ? 1 : 0)) _settingsReport.Report(problem != null ? 1 : 0, problem, this);
            }
            if (_restart || _governed != _water)
            {
                _restart = false;
                _governed = _water;
                _governor.Reset(_water.quality);
            }

            _hadTimings = false;
            double main = 0.0, wait = 0.0, render = 0.0, gpu = 0.0;
            if (_useFrameTimings && FrameTimingManager.IsFeatureEnabled())
            {
                FrameTimingManager.CaptureFrameTimings();
                if (FrameTimingManager.GetLatestTimings(1, _timings) > 0)
                {
                    FrameTiming t = _timings[0];
                    main = t.cpuMainThreadFrameTime;
                    wait = t.cpuMainThreadPresentWaitTime;
                    render = t.cpuRenderThreadFrameTime;
                    gpu = t.gpuFrameTime;
                    _hadTimings = true;
                }
            }
            float cost = GovernorRules.FrameCostMs(_hadTimings, main, wait, render, gpu, Time.unscaledDeltaTime);

            WaterQuality before = _governor.state.tier;
            _lastAction = _governor.Step(cost, _water.quality);
            WaterQuality after = _governor.state.tier;
            if (_lastAction == GovernorAction.Hold || after == before) return;
            _water.quality = after;
            tierChanged?.Invoke(this);
            Debug.Log("[Sailing+ AR Water] " + name + ": quality " + before + " -> " + after + " (median frame " +
                      _governor.decidedMedian.ToString("F1", CultureInfo.InvariantCulture) + " ms over " + _governor.settings.windowFrames +
                      " frames, budget " + _governor.settings.budgetMs.ToString("F1", CultureInfo.InvariantCulture) + " ms" +
                      (_hadTimings ? ", FrameTimingManager" : ", frame interval") + ").", this);
        }
    }
}
