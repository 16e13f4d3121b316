using System.Text;
using UnityEngine;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.InputSystem.Utilities;
using Touch = UnityEngine.InputSystem.EnhancedTouch.Touch;
using TouchPhase = UnityEngine.InputSystem.TouchPhase;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // A panel at the right edge of the screen: the water's quality tier and each effect (distortion, refraction,
    // reflection mode, caustics), so their frame-time cost can be compared as in the paper's Table 1, and a line
    // saying what actually runs (the tier caps what the toggles ask for). IMGUI only draws it: presses come from the
    // Input System (EnhancedTouch), so it works with Active Input Handling "Input System Package (New)" alone, where
    // OnGUI gets no input events. A touch presses the button under it once, when it begins.
    public sealed partial class WaterEffectsPanel : MonoBehaviour
    {
        // Built once: GUI.Toggle with GUIContent converts nothing per call.
        static readonly GUIContent[] s_Quality = { new GUIContent("Low"), new GUIContent("Medium"), new GUIContent("High") };
        static readonly GUIContent[] s_OffOn = { new GUIContent("Off"), new GUIContent("On") };
        static readonly GUIContent[] s_Reflection = { new GUIContent("Off"), new GUIContent("Planar"), new GUIContent("Analytic") };
        static readonly GUIContent s_Collapse = new GUIContent("Water effects: hide");
        static readonly GUIContent s_Expand = new GUIContent("Water effects: show");

        // Touches that began on the panel, kept until they are gone, so TapToPlace ignores them even where they end
        // off it (a tap may drift a few pixels; collapsing shrinks the panel). Fixed size: no allocation per touch.
        readonly int[] _ownTouches = new int[8];
        int _ownTouchCount;

        bool _expanded;
        PanelLayout _layout;
        bool _hasLayout;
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

        void OnEnable() => EnhancedTouchSupport.Enable();

        void OnDisable()
        {
            _hasLayout = false;
            _ownTouchCount = 0;
            // Balances the Enable above; the Input System counts the calls.
            EnhancedTouchSupport.Disable();
        }

        // True when a screen position (pixels, origin bottom left, as touches report it) lies on the panel.
        public bool Covers(Vector2 screenPosition)
            => isActiveAndEnabled && _hasLayout
               && _layout.panel.Contains(PanelLayout.GuiPoint(screenPosition, Screen.height));

        // True for a touch that began on the panel (until it is gone): TapToPlace leaves it alone.
        internal bool Owns(int touchId)
        {
            for (int i = 0; i < _ownTouchCount; i++)
                if (_ownTouches[i] == touchId) return true;
            return false;
        }

        PanelLayout CurrentLayout() => PanelLayout.Compute(Screen.safeArea, Screen.width, Screen.height, _textSize, _expanded);

        void Update()
        {
            if (_water == null)
            {
                _hasLayout = false;
                return;
            }
            _layout = CurrentLayout();
            _hasLayout = true;
            Press(Touch.activeTouches);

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

        // Each touch that begins on a button presses it once; touches that end are forgotten the frame after.
        void Press(ReadOnlyArray<Touch> touches)
        {
            for (int i = _ownTouchCount - 1; i >= 0; i--)
                if (!IsActive(touches, _ownTouches[i])) _ownTouches[i] = _ownTouches[--_ownTouchCount];
            for (int i = 0; i < touches.Count; i++)
            {
                Touch touch = touches[i];
                if (touch.phase != TouchPhase.Began) continue;
                PanelLayout.Part part = _layout.HitTest(PanelLayout.GuiPoint(touch.screenPosition, Screen.height), out Setting setting, out int choice);
                if (part == PanelLayout.Part.None) continue;
                if (_ownTouchCount < _ownTouches.Length) _ownTouches[_ownTouchCount++] = touch.touchId;
                if (part == PanelLayout.Part.Header)
                {
                    _expanded = !_expanded;
                    _layout = CurrentLayout();
                }
                else if (part == PanelLayout.Part.Choice) Select(setting, choice);
            }
        }

        static bool IsActive(ReadOnlyArray<Touch> touches, int touchId)
        {
            for (int i = 0; i < touches.Count; i++)
                if (touches[i].touchId == touchId) return true;
            return false;
        }

        // Draws only: what the GUI controls return is ignored (with Active Input Handling "Both" they would see the
        // same press the Input System already delivered to Update).
        void OnGUI()
        {
            if (_water == null) return;
            PanelLayout layout = CurrentLayout();
            if (_button == null || layout.fontSize != _fontSize)
            {
                _fontSize = layout.fontSize;
                _button = new GUIStyle(GUI.skin.button) { fontSize = _fontSize };
                _label = new GUIStyle(GUI.skin.label) { fontSize = _fontSize, alignment = TextAnchor.MiddleLeft, wordWrap = true };
            }

            GUI.Box(layout.panel, string.Empty);
            GUI.Button(layout.header, _expanded ? s_Collapse : s_Expand, _button);
            if (!layout.expanded) return;

            Row(layout, Setting.Quality, "Quality", s_Quality);
            Row(layout, Setting.Distortion, "Distortion", s_OffOn);
            Row(layout, Setting.Refraction, "Refraction", s_OffOn);
            Row(layout, Setting.Reflection, "Reflection", s_Reflection);
            Row(layout, Setting.Caustics, "Caustics", s_OffOn);

            GUI.Label(layout.Status, _status, _label);
        }

        // One setting's row: its caption and its choices, the selected one drawn pressed.
        void Row(in PanelLayout layout, Setting setting, string caption, GUIContent[] choices)
        {
            GUI.Label(layout.Caption(setting), caption, _label);
            int selected = Selected(setting);
            for (int i = 0; i < choices.Length; i++) GUI.Toggle(layout.Choice(setting, i), i == selected, choices[i], _button);
        }

        // The choice a setting's row shows: the quality tier (Low, Medium, High), Off/On, or the reflection mode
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

        // What a press on a setting's button does: the water takes the choice if it differs (each setter rebuilds the
        // material's keywords). Choices outside the row's are ignored, as no button produces them.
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
