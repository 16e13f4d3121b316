using System;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // Frame-time statistics over the last few seconds, fed with explicit frame durations (no engine calls),
    // in the terms of the paper's Table 1: min, max and average fps. Samples live in a ring buffer allocated
    // once, so Add and Summarize never allocate.
    internal sealed class FrameTimeStats
    {
        public const float DefaultWindowSeconds = 5f;
        public const float DefaultIntervalSeconds = 1f;
        // 5 s at 240 Hz: more than any phone display refreshes.
        public const int DefaultCapacity = 1200;

        readonly float[] _samples;
        int _start;
        int _count;
        double _sum;

        public FrameTimeStats(float windowSeconds = DefaultWindowSeconds, float intervalSeconds = DefaultIntervalSeconds,
            int capacity = DefaultCapacity)
        {
            if (!(windowSeconds > 0f) || float.IsInfinity(windowSeconds))
                throw new ArgumentOutOfRangeException(nameof(windowSeconds), windowSeconds, "The window must be a positive, finite number of seconds.");
            if (!(intervalSeconds > 0f) || intervalSeconds > windowSeconds)
                throw new ArgumentOutOfRangeException(nameof(intervalSeconds), intervalSeconds, "The fps interval must be positive and no longer than the window.");
            if (capacity < 1)
                throw new ArgumentOutOfRangeException(nameof(capacity), capacity, "The buffer must hold at least one frame.");
            this.windowSeconds = windowSeconds;
            this.intervalSeconds = intervalSeconds;
            _samples = new float[capacity];
        }

        public float windowSeconds { get; }
        public float intervalSeconds { get; }
        public int capacity => _samples.Length;

        // Frames currently in the window.
        public int count => _count;

        // Samples refused by Add (NaN, infinite, zero or negative) since construction or Clear.
        public int rejectedCount { get; private set; }

        // Adds one frame's duration in seconds (e.g. Time.unscaledDeltaTime). Returns false, and keeps the
        // window unchanged, for a duration that is not a positive finite number.
        public bool Add(float deltaTime)
        {
            if (!(deltaTime > 0f) || float.IsInfinity(deltaTime))
            {
                rejectedCount++;
                return false;
            }
            if (_count == _samples.Length) RemoveOldest();
            _samples[(_start + _count) % _samples.Length] = deltaTime;
            _count++;
            _sum += deltaTime;
            // Keep the fewest newest frames that still cover the window, so it spans at least windowSeconds
            // once that much time has been recorded.
            while (_count > 1 && _sum - _samples[_start] >= windowSeconds) RemoveOldest();
            return true;
        }

        public void Clear()
        {
            _start = 0;
            _count = 0;
            _sum = 0;
            rejectedCount = 0;
        }

        public FrameTimeSummary Summarize()
        {
            if (_count == 0) return new FrameTimeSummary(0, 0f, 0f, 0f, 0, intervalSeconds, 0f, 0f);

            double total = 0;
            float minDt = float.MaxValue, maxDt = 0f;
            int intervals = 0, framesInInterval = 0;
            double intervalTime = 0;
            double minFps = double.MaxValue, maxFps = 0;
            // Newest to oldest, so the latest interval is always a complete one.
            for (int i = _count - 1; i >= 0; i--)
            {
                float dt = _samples[(_start + i) % _samples.Length];
                total += dt;
                if (dt < minDt) minDt = dt;
                if (dt > maxDt) maxDt = dt;
                framesInInterval++;
                intervalTime += dt;
                if (intervalTime >= intervalSeconds)
                {
                    double fps = framesInInterval / intervalTime;
                    if (fps < minFps) minFps = fps;
                    if (fps > maxFps) maxFps = fps;
                    intervals++;
                    framesInInterval = 0;
                    intervalTime = 0;
                }
            }
            // Resynchronise the running sum so add/subtract rounding cannot drift over a long session.
            _sum = total;
            if (intervals == 0) minFps = maxFps = 0;
            return new FrameTimeSummary(_count, (float)total, minDt * 1000f, maxDt * 1000f,
                intervals, intervalSeconds, (float)minFps, (float)maxFps);
        }

        void RemoveOldest()
        {
            _sum -= _samples[_start];
            _start = (_start + 1) % _samples.Length;
            _count--;
            if (_count == 0) _sum = 0;
        }
    }
}
