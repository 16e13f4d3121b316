using System.Text;
using UnityEngine;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // An IMGUI panel at the right edge of the screen: the water's quality tier and each effect (distortion,
    // refraction, reflection mode, caustics), so their frame-time cost can be compared as in the paper's
    // Table 1, and a line saying what actually runs (the tier caps what the toggles ask for). IMGUI gets input
    // at run time only with Active Input Handling "Both" (README, "Build to an Android phone").
    public sealed partial class WaterEffectsPanel : MonoBehaviour
    {
        // Built once: GUI.Toolbar with GUIContent[] converts nothing per call.
        static readonly GUIContent[] s_Quality = { new GUIContent("Low"), new GUIContent("Medium"), new GUIContent("High") };
        static readonly GUIContent[] s_OffOn = { new GUIContent("Off"), new GUIContent("On") };
        static readonly GUIContent[] s_Reflection = { new GUIContent("Off"), new GUIContent("Planar"), new GUIContent("Analytic") };
        static readonly GUIContent s_Collapse = new GUIContent("Water effects: hide");
        static readonly GUIContent s_Expand = new GUIContent("Water effects: show");

        // Header, five setting rows, then two lines of status.
        const int SettingRows = 5;
        const float StatusRows = 2f;

        bool _expanded;
        Rect _panel;
        int _fontSize;
        GUIStyle _button;
        GUIStyle _label;
        readonly StringBuilder _text = new StringBuilder(128);
        string _status = string.Empty;
        bool _statusValid;
        bool _shownReady;
        WaterEffects _shownEffects;
        RefractionSource _shownSource;

        void Awake()
        {
            // OnGUI below uses GUI only, never GUILayout: skip the layout pass.
            useGUILayout = false;
            _expanded = _startExpanded;
        }

        void OnDisable() => _panel = Rect.zero;

        // True when a screen position (pixels, origin bottom left, as touches report it) lies on the panel, so
        // TapToPlace can ignore a tap that was meant for a button.
        public bool Covers(Vector2 screenPosition)
        {
            if (!isActiveAndEnabled) return false;
            return _panel.Contains(new Vector2(screenPosition.x, Screen.height - screenPosition.y));
        }

        void Update()
        {
            if (_water == null) return;
            // The status string is rebuilt only when what runs changes, so reading it each frame allocates nothing.
            bool ready = _water.isReady;
            WaterEffects effects = _water.effects;
            RefractionSource source = _water.refractionSource;
            if (_statusValid && ready == _shownReady && source == _shownSource && Same(effects, _shownEffects)) return;
            _statusValid = true;
            _shownReady = ready;
            _shownEffects = effects;
            _shownSource = source;
            _status = Describe(ready, effects, source);
        }

        void OnGUI()
        {
            if (_water == null)
            {
                _panel = Rect.zero;
                return;
            }
            int fontSize = Mathf.Max(12, Mathf.RoundToInt(Mathf.Min(Screen.width, Screen.height) * _textSize));
            if (_button == null || fontSize != _fontSize)
            {
                _fontSize = fontSize;
                _button = new GUIStyle(GUI.skin.button) { fontSize = fontSize };
                _label = new GUIStyle(GUI.skin.label) { fontSize = fontSize, alignment = TextAnchor.MiddleLeft, wordWrap = true };
            }

            // Right edge of the safe area, centred vertically: clear of the frame-time overlay (top left) and
            // the hints (bottom). Screen.safeArea has its origin at the bottom left, GUI at the top left.
            Rect safe = Screen.safeArea;
            float margin = fontSize * 0.5f;
            float row = fontSize * 2f;
            float width = Mathf.Min(fontSize * 19f, safe.width - 2f * margin);
            float height = _expanded ? row * (1 + SettingRows + StatusRows) + margin * 2f : row + margin * 2f;
            float safeTop = Screen.height - safe.yMax;
            float top = Mathf.Max(safeTop + margin, safeTop + (safe.height - height) * 0.5f);
            _panel = new Rect(safe.xMax - margin - width, top, width, height);

            GUI.Box(_panel, string.Empty);
            float x = _panel.x + margin, y = _panel.y + margin, inner = width - 2f * margin;
            if (GUI.Button(new Rect(x, y, inner, row * 0.9f), _expanded ? s_Collapse : s_Expand, _button)) _expanded = !_expanded;
            if (!_expanded) return;

            float caption = Mathf.Min(fontSize * 5.5f, inner * 0.35f);
            var captionRect = new Rect(x, y, caption, row * 0.9f);
            var choiceRect = new Rect(x + caption, y, inner - caption, row * 0.9f);

            Row(Setting.Quality, "Quality", s_Quality, ref captionRect, ref choiceRect, row);
            Row(Setting.Distortion, "Distortion", s_OffOn, ref captionRect, ref choiceRect, row);
            Row(Setting.Refraction, "Refraction", s_OffOn, ref captionRect, ref choiceRect, row);
            Row(Setting.Reflection, "Reflection", s_Reflection, ref captionRect, ref choiceRect, row);
            Row(Setting.Caustics, "Caustics", s_OffOn, ref captionRect, ref choiceRect, row);

            GUI.Label(new Rect(x, captionRect.yMax + row * 0.1f, inner, row * StatusRows), _status, _label);
        }

        // One setting's row: its caption and a toolbar of its choices, which Select applies.
        void Row(Setting setting, string caption, GUIContent[] choices, ref Rect captionRect, ref Rect choiceRect, float row)
        {
            captionRect.y += row;
            choiceRect.y += row;
            GUI.Label(captionRect, caption, _label);
            Select(setting, GUI.Toolbar(choiceRect, Selected(setting), choices, _button));
        }

        // The choice a setting's toolbar shows: the quality tier (Low, Medium, High), Off/On, or the reflection mode
        // (Off, Planar, Analytic), as the water has it now. -1 without a water.
        public int Selected(Setting setting)
        {
            if (_water == null) return -1;
            switch (setting)
            {
                case Setting.Quality: return (int)_water.quality;
                case Setting.Distortion: return _water.distortion ? 1 : 0;
                case Setting.Refraction: return _water.refraction ? 1 : 0;
                case Setting.Reflection: return (int)_water.reflection;
                case Setting.Caustics: return _water.caustics ? 1 : 0;
                default: return -1;
            }
        }

        // What a press on a setting's toolbar does: the water takes the choice if it differs (each setter rebuilds the
        // material's keywords). Choices outside the toolbar's are ignored, as the toolbar cannot produce them.
        public void Select(Setting setting, int choice)
        {
            if (_water == null || choice == Selected(setting) || choice < 0) return;
            switch (setting)
            {
                case Setting.Quality: if (choice < s_Quality.Length) _water.quality = (WaterQuality)choice; break;
                case Setting.Distortion: if (choice < s_OffOn.Length) _water.distortion = choice == 1; break;
                case Setting.Refraction: if (choice < s_OffOn.Length) _water.refraction = choice == 1; break;
                case Setting.Reflection: if (choice < s_Reflection.Length) _water.reflection = (ReflectionMode)choice; break;
                case Setting.Caustics: if (choice < s_OffOn.Length) _water.caustics = choice == 1; break;
            }
        }

        static bool Same(WaterEffects a, WaterEffects b)
            => a.distortion == b.distortion && a.refraction == b.refraction && a.reflection == b.reflection && a.caustics == b.caustics;

        string Describe(bool ready, WaterEffects effects, RefractionSource source)
        {
            if (!ready) return "The water is not running yet: tap a surface to place it.";
            _text.Clear();
            _text.Append("Runs:");
            int count = 0;
            if (effects.distortion) Item("distortion", ref count);
            if (effects.refraction)
                Item(source == RefractionSource.OpaqueTexture ? "refraction (opaque texture)"
                    : source == RefractionSource.CameraFeed ? "refraction (camera feed)" : "refraction (no source)", ref count);
            if (effects.reflection == ReflectionMode.Planar) Item("planar reflection", ref count);
            else if (effects.reflection == ReflectionMode.Analytic) Item("analytic reflection", ref count);
            if (effects.caustics) Item("caustics", ref count);
            if (count == 0) _text.Append(" the base shader only");
            return _text.ToString();
        }

        void Item(string name, ref int count)
        {
            _text.Append(count == 0 ? " " : ", ").Append(name);
            count++;
        }
    }
}
