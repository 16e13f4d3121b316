using UnityEngine.Emulation;

namespace UnityEngine
{
    // Advanced by the emulated player loop by the step its caller chooses (PlayerLoop.Frame); time in double.
    public class Time
    {
        public static float time => (float)PlayerLoop.time;
        public static double timeAsDouble => PlayerLoop.time;
        public static float deltaTime => PlayerLoop.deltaTime * PlayerLoop.timeScale;
        public static float unscaledDeltaTime => PlayerLoop.deltaTime;
        public static float unscaledTime => (float)PlayerLoop.unscaledTime;
        public static double unscaledTimeAsDouble => PlayerLoop.unscaledTime;
        public static float realtimeSinceStartup => (float)PlayerLoop.unscaledTime;
        public static float timeScale { get => PlayerLoop.timeScale; set => PlayerLoop.timeScale = value < 0f ? 0f : value; }
        public static int frameCount => PlayerLoop.frameCount;
        // Unity: a fixed frame time whatever the real time (0: off); the emulated runner steps frames of it.
        public static float captureDeltaTime { get => PlayerLoop.captureDeltaTime; set => PlayerLoop.captureDeltaTime = value > 0f && !float.IsInfinity(value) ? value : 0f; }
    }
}
