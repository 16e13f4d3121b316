using UnityEngine;

namespace SailingPlus.ARWater
{
    // Logs a component's state once per change, never per frame. The inspector shows the same text.
    internal struct ProblemReport
    {
        int _reported;
        bool _hasReported;

        // True when the value differs from the last one reported (only then does the caller build the text).
        public bool Changed(int value) => !_hasReported || value != _reported;

        public void Report(int value, string message, Object context, bool warning = true)
        {
            if (!Changed(value)) return;
            _reported = value;
            _hasReported = true;
            if (string.IsNullOrEmpty(message)) return;
            string line = "[Sailing+ AR Water] " + context.name + ": " + message.Replace("\n", " ");
            if (warning) Debug.LogWarning(line, context);
            else Debug.Log(line, context);
        }

        public void Reset() => _hasReported = false;
    }
}
