using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class WaterQualityGovernor
    {
        [SerializeField, Tooltip("The water whose quality tier the governor steps. It never goes above the tier set on the water (or later chosen there), and gives that tier back when disabled.")]
        WaterSurface _water = null;

        [SerializeField, Min(1f), Tooltip("Frame time to keep, in milliseconds: 33.3 for the AR camera's 30 fps.")]
        float _budgetMs = GovernorSettings.DefaultBudgetMs;

        [SerializeField, Range(0f, 1f), Tooltip("Step down when the median frame time exceeds the budget by more than this fraction (a capped frame jitters around the budget).")]
        float _overBudget = 0.05f;

        [SerializeField, Range(0.1f, 1f), Tooltip("Step up only when the median frame time is below this fraction of the budget. Between the two thresholds nothing changes.")]
        float _headroom = 0.75f;

        [SerializeField, Range(5, 300), Tooltip("Frames whose median decides. The window restarts at every change, so each tier is judged on its own frames.")]
        int _windowFrames = 30;

        [SerializeField, Min(1), Tooltip("Frames in a tier before stepping up; doubled each time a step up into that tier had to be taken back.")]
        int _upHoldFrames = 150;

        [SerializeField, Min(0), Tooltip("A step down within this many frames of a step up counts as a failed step up.")]
        int _probationFrames = 90;

        [SerializeField, Tooltip("Read the CPU and GPU work times of FrameTimingManager where the player has Frame Timing Stats on (they show headroom under the 30 fps cap); otherwise, or when off, the frame interval (Time.unscaledDeltaTime), which on a capped phone can only show overload.")]
        bool _useFrameTimings = true;

        /// <summary>
        /// The water whose quality tier the governor steps. It never goes above the tier set on the water (or later
        /// chosen there), and gives that tier back when disabled.
        /// </summary>
        public WaterSurface water
        {
            get => _water;
            set { _water = value; _restart = true; }
        }

        /// <summary>Frame time to keep, in milliseconds: 33.3 for the AR camera's 30 fps.</summary>
        public float budgetMs
        {
            get => _budgetMs;
            set { _budgetMs = value; _settingsDirty = true; }
        }

        /// <summary>
        /// Step down when the median frame time exceeds the budget by more than this fraction (a capped frame jitters
        /// around the budget).
        /// </summary>
        public float overBudget
        {
            get => _overBudget;
            set { _overBudget = value; _settingsDirty = true; }
        }

        /// <summary>
        /// Step up only when the median frame time is below this fraction of the budget. Between the two thresholds
        /// nothing changes.
        /// </summary>
        public float headroom
        {
            get => _headroom;
            set { _headroom = value; _settingsDirty = true; }
        }

        /// <summary>
        /// Frames whose median decides. The window restarts at every change, so each tier is judged on its own frames.
        /// </summary>
        public int windowFrames
        {
            get => _windowFrames;
            set { _windowFrames = value; _settingsDirty = true; }
        }

        /// <summary>
        /// Frames in a tier before stepping up; doubled each time a step up into that tier had to be taken back.
        /// </summary>
        public int upHoldFrames
        {
            get => _upHoldFrames;
            set { _upHoldFrames = value; _settingsDirty = true; }
        }

        /// <summary>A step down within this many frames of a step up counts as a failed step up.</summary>
        public int probationFrames
        {
            get => _probationFrames;
            set { _probationFrames = value; _settingsDirty = true; }
        }

        /// <summary>
        /// Read the CPU and GPU work times of FrameTimingManager where the player has Frame Timing Stats on (they show
        /// headroom under the 30 fps cap); otherwise, or when off, the frame interval (Time.unscaledDeltaTime), which
        /// on a capped phone can only show overload.
        /// </summary>
        public bool useFrameTimings
        {
            get => _useFrameTimings;
            set => _useFrameTimings = value;
        }

        GovernorSettings Settings() => new GovernorSettings
        {
            budgetMs = _budgetMs,
            overBudget = _overBudget,
            headroom = _headroom,
            windowFrames = _windowFrames,
            upHoldFrames = _upHoldFrames,
            probationFrames = _probationFrames,
        };

        void OnValidate() => _settingsDirty = true;
    }
}
