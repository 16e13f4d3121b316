using UnityEngine.Events;

namespace UnityEngine
{
    public class Application
    {
        public static bool isPlaying => throw StandInEngine.Missing();

        public static event UnityAction onBeforeRender { add => throw StandInEngine.Missing(); remove => throw StandInEngine.Missing(); }

        public delegate void LogCallback(string condition, string stackTrace, LogType type);

        public static event LogCallback logMessageReceived { add => throw StandInEngine.Missing(); remove => throw StandInEngine.Missing(); }
    }
}
