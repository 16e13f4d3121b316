namespace UnityEngine
{
    public class GUI
    {
        public static GUISkin skin { set => throw StandInEngine.Missing(); get => throw StandInEngine.Missing(); }

        public static void Label(Rect position, string text, GUIStyle style) => throw StandInEngine.Missing();
        public static void Box(Rect position, string text) => throw StandInEngine.Missing();
        public static bool Button(Rect position, GUIContent content, GUIStyle style) => throw StandInEngine.Missing();
        public static bool Toggle(Rect position, bool value, GUIContent content, GUIStyle style) => throw StandInEngine.Missing();
    }
}
