using System;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // Writes a FrameTimeSummary as two lines of text into a caller-owned char buffer, without allocating:
    //   FPS avg 29.8  min 24.0  max 30.0  (1.0 s)
    //   ms  avg 33.6  min 16.2  max 41.7  (frame)
    // Values with one decimal, invariant culture; "--" for a value that does not exist yet (fps before one
    // full interval) or is out of range.
    internal static class FrameTimeText
    {
        // Upper bound of Write's output: 56 characters of fixed text plus seven numbers of at most
        // 9 characters each ("-999999.9"), with room to spare.
        public const int MaxLength = 128;

        // Values this large or larger print as "--", which bounds the length of every number.
        const double Limit = 1e6;

        public static int Write(in FrameTimeSummary summary, char[] buffer)
        {
            if (buffer == null) throw new ArgumentNullException(nameof(buffer));
            if (buffer.Length < MaxLength)
                throw new ArgumentException($"The buffer must hold at least {MaxLength} characters.", nameof(buffer));

            bool hasFrames = summary.frameCount > 0;
            bool hasIntervals = summary.intervalCount > 0;
            int n = 0;
            Append(buffer, ref n, "FPS avg ");
            AppendValue(buffer, ref n, summary.averageFps, hasFrames);
            Append(buffer, ref n, "  min ");
            AppendValue(buffer, ref n, summary.minFps, hasIntervals);
            Append(buffer, ref n, "  max ");
            AppendValue(buffer, ref n, summary.maxFps, hasIntervals);
            Append(buffer, ref n, "  (");
            AppendValue(buffer, ref n, summary.intervalSeconds, true);
            Append(buffer, ref n, " s)\nms  avg ");
            AppendValue(buffer, ref n, summary.averageMs, hasFrames);
            Append(buffer, ref n, "  min ");
            AppendValue(buffer, ref n, summary.minMs, hasFrames);
            Append(buffer, ref n, "  max ");
            AppendValue(buffer, ref n, summary.maxMs, hasFrames);
            Append(buffer, ref n, "  (frame)");
            return n;
        }

        static void Append(char[] buffer, ref int n, string text)
        {
            for (int i = 0; i < text.Length; i++) buffer[n++] = text[i];
        }

        // One decimal, rounded half away from zero.
        static void AppendValue(char[] buffer, ref int n, float value, bool exists)
        {
            if (!exists || float.IsNaN(value) || Math.Abs((double)value) >= Limit)
            {
                Append(buffer, ref n, "--");
                return;
            }
            long tenths = (long)Math.Round(Math.Abs((double)value) * 10.0, MidpointRounding.AwayFromZero);
            if (value < 0f && tenths != 0) buffer[n++] = '-';
            long whole = tenths / 10;
            int start = n;
            do
            {
                buffer[n++] = (char)('0' + (int)(whole % 10));
                whole /= 10;
            } while (whole > 0);
            Array.Reverse(buffer, start, n - start);
            buffer[n++] = '.';
            buffer[n++] = (char)('0' + (int)(tenths % 10));
        }
    }
}
