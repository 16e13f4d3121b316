using UnityEngine;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // Where the effects panel's parts are, in GUI coordinates (pixels, origin top left). One function serves the
    // drawing (OnGUI) and the hit-testing of Input System presses (Update), so a press acts on the button drawn there.
    // Touches report positions with the origin at the bottom left: GuiPoint flips them.
    internal readonly struct PanelLayout
    {
        // Header, five setting rows, then two lines of status.
        internal const int SettingRows = 5;
        internal const float StatusRows = 2f;

        internal enum Part { None, Panel, Header, Choice }

        internal readonly Rect panel;
        internal readonly Rect header;
        internal readonly int fontSize;
        internal readonly bool expanded;
        readonly float _x, _inner, _caption, _row, _firstRowY;

        PanelLayout(Rect panel, Rect header, int fontSize, bool expanded, float x, float inner, float caption, float row, float firstRowY)
        {
            this.panel = panel;
            this.header = header;
            this.fontSize = fontSize;
            this.expanded = expanded;
            _x = x;
            _inner = inner;
            _caption = caption;
            _row = row;
            _firstRowY = firstRowY;
        }

        // At the right edge of the safe area (origin bottom left, as Screen.safeArea has it), centred vertically when
        // expanded: clear of the frame-time overlay (top left) and the hints (bottom). textSize: text height over the
        // shorter screen side.
        internal static PanelLayout Compute(Rect safeArea, int screenWidth, int screenHeight, float textSize, bool expanded)
        {
            int fontSize = Mathf.Max(12, Mathf.RoundToInt(Mathf.Min(screenWidth, screenHeight) * textSize));
            float margin = fontSize * 0.5f;
            float row = fontSize * 2f;
            float width = Mathf.Max(0f, Mathf.Min(fontSize * 19f, safeArea.width - 2f * margin));
            float full = row * (1 + SettingRows + StatusRows) + margin * 2f;
            float height = expanded ? full : row + margin * 2f;
            // Placed as the expanded panel whether expanded or not: the header stays under the finger that toggles it,
            // and collapsed it leaves the middle of the screen (where one taps the floor) free.
            float safeTop = screenHeight - safeArea.yMax;
            float top = Mathf.Max(safeTop + margin, safeTop + (safeArea.height - full) * 0.5f);
            var panel = new Rect(safeArea.xMax - margin - width, top, width, height);
            float x = panel.x + margin, y = panel.y + margin, inner = Mathf.Max(0f, width - 2f * margin);
            float caption = Mathf.Min(fontSize * 5.5f, inner * 0.35f);
            return new PanelLayout(panel, new Rect(x, y, inner, row * 0.9f), fontSize, expanded, x, inner, caption, row, y + row);
        }

        // A touch's screen position (origin bottom left) in GUI coordinates (origin top left).
        internal static Vector2 GuiPoint(Vector2 screenPosition, int screenHeight) => new Vector2(screenPosition.x, screenHeight - screenPosition.y);

        // How many choices a setting's row has: Low/Medium/High, Off/On, or Off/Planar/Analytic.
        internal static int ChoiceCount(WaterEffectsPanel.Setting setting)
            => setting == WaterEffectsPanel.Setting.Quality || setting == WaterEffectsPanel.Setting.Reflection ? 3 : 2;

        internal Rect Caption(WaterEffectsPanel.Setting setting) => new Rect(_x, RowY(setting), _caption, _row * 0.9f);

        // One choice's button: the row right of its caption, split evenly.
        internal Rect Choice(WaterEffectsPanel.Setting setting, int choice)
        {
            float width = (_inner - _caption) / ChoiceCount(setting);
            return new Rect(_x + _caption + choice * width, RowY(setting), width, _row * 0.9f);
        }

        internal Rect Status => new Rect(_x, _firstRowY + SettingRows * _row, _inner, _row * StatusRows);

        float RowY(WaterEffectsPanel.Setting setting) => _firstRowY + (int)setting * _row;

        // What a point (GUI coordinates) is on: the header, a choice (its setting and index; only while expanded), the
        // panel elsewhere, or nothing.
        internal Part HitTest(Vector2 guiPoint, out WaterEffectsPanel.Setting setting, out int choice)
        {
            setting = default;
            choice = -1;
            if (!panel.Contains(guiPoint)) return Part.None;
            if (header.Contains(guiPoint)) return Part.Header;
            if (!expanded) return Part.Panel;
            for (int s = 0; s < SettingRows; s++)
            {
                var candidate = (WaterEffectsPanel.Setting)s;
                for (int c = 0, count = ChoiceCount(candidate); c < count; c++)
                {
                    if (!Choice(candidate, c).Contains(guiPoint)) continue;
                    setting = candidate;
                    choice = c;
                    return Part.Choice;
                }
            }
            return Part.Panel;
        }
    }
}
