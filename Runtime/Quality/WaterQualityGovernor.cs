using System.Globalization;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Keeps the frame within its budget by stepping a water's quality tier: down when the median frame time of a
    // window exceeds the budget, back up (never above the tier the user chose) when there is clear headroom, with
    // a hold that doubles after each step up that had to be taken back, so it never flaps. Every decision is
    // GovernorRules' (through FrameBudgetGovernor); this component reads the frame time, writes the tier and logs
    // each change once.
    [DisallowMultipleComponent]
    [AddComponentMenu("Sailing+/AR Water/Water Quality Governor")]
    public sealed partial class WaterQualityGovernor : MonoBehaviour
    {
        // The tier the governor keeps the water at (the water's own while it has not stepped).
        public WaterQuality tier => _governor != null ? _governor.state.tier : WaterQuality.High;

        // The tier the user chose: the governor never goes above it.
        public WaterQuality ceiling => _governor != null ? _governor.ceiling : WaterQuality.High;

        public GovernorAction lastAction => _lastAction;

        // Raised when the governor steps the water's tier (after it set WaterSurface.quality).
        public event System.Action<WaterQualityGovernor> tierChanged;

        // Median frame cost (ms) of the current window; NaN until the window is full.
        public float median => _governor != null ? _governor.median : float.NaN;

        // Whether the last frame's cost came from FrameTimingManager rather than the frame interval.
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
