namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // What FrameTimeStats reports for its window: the columns of the paper's Table 1 (min, max and average fps)
    // plus the frame times behind them. All values are 0 when the window holds no frame.
    public readonly struct FrameTimeSummary
    {
        public FrameTimeSummary(int frameCount, float seconds, float minMs, float maxMs,
            int intervalCount, float intervalSeconds, float minFps, float maxFps)
        {
            this.frameCount = frameCount;
            this.seconds = seconds;
            this.minMs = minMs;
            this.maxMs = maxMs;
            this.intervalCount = intervalCount;
            this.intervalSeconds = intervalSeconds;
            this.minFps = minFps;
            this.maxFps = maxFps;
        }

        // Frames in the window and their total duration in seconds.
        public int frameCount { get; }
        public float seconds { get; }

        // Frames per second over the whole window (frames / seconds), and the mean frame time.
        public float averageFps => seconds > 0f ? frameCount / seconds : 0f;
        public float averageMs => frameCount > 0 ? seconds * 1000f / frameCount : 0f;

        // Shortest and longest single frame, in milliseconds.
        public float minMs { get; }
        public float maxMs { get; }

        // Min and max fps as an fps counter shows them: frames counted over consecutive intervals of
        // intervalSeconds (newest first). Per-frame extremes are minMs/maxMs; a single 41 ms frame in a
        // steady 30 fps second reads 24 fps per frame but ~29 fps per second. 0 until one interval is complete.
        public int intervalCount { get; }
        public float intervalSeconds { get; }
        public float minFps { get; }
        public float maxFps { get; }
    }
}
