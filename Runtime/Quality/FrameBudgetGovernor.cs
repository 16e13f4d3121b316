using System;

namespace SailingPlus.ARWater
{
    // The governor without the engine (WaterQualityGovernor, tests and Tools~/bench feed it); Step never allocates.
    internal sealed class FrameBudgetGovernor
    {
        readonly float[] _window;
        readonly float[] _scratch;
        int _next;
        int _count;
        GovernorSettings _settings;
        GovernorState _state;
        WaterQuality _ceiling;
        bool _started;

        public FrameBudgetGovernor(GovernorSettings settings)
        {
            _window = new float[GovernorSettings.MaximumWindowFrames];
            _scratch = new float[GovernorSettings.MaximumWindowFrames];
            this.settings = settings;
        }

        // Sanitised on assignment (settingsProblem says what was replaced); the window restarts.
        public GovernorSettings settings
        {
            get => _settings;
            set
            {
                _settings = GovernorRules.Sanitize(value, out string problem);
                settingsProblem = problem;
                ClearWindow();
            }
        }

        public string settingsProblem { get; private set; }

        public GovernorState state => _state;

        // The tier the user chose: the governor never goes above it.
        public WaterQuality ceiling => _ceiling;

        // The median of the current window (NaN until it is full).
        public float median { get; private set; } = float.NaN;

        // The median the last change was decided on (NaN before the first change).
        public float decidedMedian { get; private set; } = float.NaN;

        // Frames of the current tier in the window.
        public int windowCount => _count;

        // Frame costs refused (NaN, infinite, zero or negative) since the last Reset.
        public int rejectedSamples { get; private set; }

        // Starts over at the tier the user chose.
        public void Reset(WaterQuality userTier)
        {
            _ceiling = GovernorRules.Clamp(userTier);
            _state = GovernorState.Start(_ceiling);
            rejectedSamples = 0;
            decidedMedian = float.NaN;
            ClearWindow();
            _started = true;
        }

        // A tier the governor did not choose is the user's new choice: it starts over from it.
        public GovernorAction Step(float costMs, WaterQuality currentTier)
        {
            if (!_started || GovernorRules.Clamp(currentTier) != _state.tier) Reset(currentTier);

            if (costMs > 0f && !float.IsInfinity(costMs))
            {
                _window[_next] = costMs;
                _next = (_next + 1) % _settings.windowFrames;
                if (_count < _settings.windowFrames) _count++;
            }
            else rejectedSamples++;

            median = _count >= _settings.windowFrames ? GovernorRules.Median(_window, _count, _scratch) : float.NaN;
            GovernorAction action = GovernorRules.Decide(_settings, _state, _ceiling, median, _count);
            _state = GovernorRules.Apply(_settings, _state, action);
            if (action != GovernorAction.Hold)
            {
                decidedMedian = median;
                ClearWindow();
            }
            return action;
        }

        void ClearWindow()
        {
            _next = 0;
            _count = 0;
            median = float.NaN;
        }
    }
}
