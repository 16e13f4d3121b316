using System;
using System.Text;

namespace SailingPlus.ARWater
{
    // The components' problem messages: one line per flag that is set. Built only when the problems change
    // (ProblemReport), so the boxing of HasFlag is not a per-frame allocation.
    internal static class ProblemText
    {
        public static void Append<T>(StringBuilder text, T problems, T flag, string line) where T : struct, Enum
        {
            if (!problems.HasFlag(flag)) return;
            if (text.Length > 0) text.Append('\n');
            text.Append(line);
        }
    }
}
