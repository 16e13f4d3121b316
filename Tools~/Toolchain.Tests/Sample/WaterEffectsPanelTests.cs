using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.InputSystem.EnhancedTouch;
using Setting = SailingPlus.ARWater.Samples.ARWaterDemo.WaterEffectsPanel.Setting;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    // The sample's effects panel pressed through the Input System (EnhancedTouch on the simulated touchscreen), as
    // with Active Input Handling "Input System Package (New)" alone: OnGUI is not run, so only the Input System path
    // can press it. Positions are worked out here in touch coordinates (origin bottom left) from the GUI rectangles.
    [NonParallelizable]
    public class WaterEffectsPanelTests
    {
        PlayingSample _sample;
        WaterEffectsPanel _panel;
        WaterSurface _water;
        TapToPlace _tap;

        [SetUp]
        public void SetUp()
        {
            _sample = new PlayingSample();
            AssetLoader.LoadedScene scene = _sample.Load();
            _water = scene.Find("AR Water").GetComponent<WaterSurface>();
            _panel = Object.FindAnyObjectByType<WaterEffectsPanel>();
            _tap = Object.FindAnyObjectByType<TapToPlace>();
            // Looking steeply down, so every point of the screen (the panel's too) sees the floor.
            Camera.main.transform.rotation = Quaternion.Euler(70f, 0f, 0f);
            PlayingSample.Frames(30);
            Assert.That(_panel.isExpanded, Is.True, "the sample's panel starts expanded");
        }

        [TearDown]
        public void TearDown() => _sample.Dispose();

        PanelLayout Layout() => PanelLayout.Compute(Screen.safeArea, Screen.width, Screen.height, _panel.textSize, _panel.isExpanded);

        // The centre of a GUI rectangle (origin top left) where a touch reports it (origin bottom left).
        static Vector2 TouchAt(Rect gui) => new Vector2(gui.center.x, Screen.height - gui.center.y);

        [Test]
        public void ATouchOnAChoicesButtonSelectsItAndNoOtherSetting()
        {
            Assert.That(_water.distortion && _water.caustics, Is.True);
            // Distortion's row is the second from the top: its mirror image about the screen's middle is the caustics
            // row, so a touch read without flipping its y would switch caustics instead.
            PlayingSample.Tap(TouchAt(Layout().Choice(Setting.Distortion, 0)));
            Assert.That(_water.distortion, Is.False, "Distortion: Off pressed");
            Assert.That(_water.caustics, Is.True, "caustics untouched");

            PlayingSample.Tap(TouchAt(Layout().Choice(Setting.Reflection, 2)));
            Assert.That(_water.reflection, Is.EqualTo(ReflectionMode.Analytic));
            PlayingSample.Tap(TouchAt(Layout().Choice(Setting.Quality, 0)));
            Assert.That(_water.quality, Is.EqualTo(WaterQuality.Low));
            Assert.That(_sample.Logs.Where(l => l.type != LogType.Log), Is.Empty);
        }

        [Test]
        public void ATouchBesideTheButtonsChangesNothing()
        {
            WaterQuality quality = _water.quality;
            ReflectionMode reflection = _water.reflection;
            bool distortion = _water.distortion, refraction = _water.refraction, caustics = _water.caustics;
            PanelLayout layout = Layout();
            // On the panel (a caption, the status line) and off it (left of the panel).
            PlayingSample.Tap(TouchAt(layout.Caption(Setting.Quality)));
            PlayingSample.Tap(TouchAt(layout.Caption(Setting.Caustics)));
            PlayingSample.Tap(TouchAt(layout.Status));
            PlayingSample.Tap(TouchAt(layout.Choice(Setting.Distortion, 0)) - new Vector2(layout.panel.width, 0f));
            Assert.That((_water.quality, _water.reflection, _water.distortion, _water.refraction, _water.caustics),
                Is.EqualTo((quality, reflection, distortion, refraction, caustics)));
            Assert.That(_panel.isExpanded, Is.True);
        }

        [Test]
        public void OneTouchPressesOnceHoweverLongItIsHeld()
        {
            // The header toggles: pressed every frame it would flip back and forth.
            Vector2 header = TouchAt(Layout().header);
            SimulatedTouchscreen.BeginTouch(0, header);
            PlayingSample.Frames(2);
            Assert.That(_panel.isExpanded, Is.False, "pressed once: collapsed");
            PlayingSample.Frames(9);
            Assert.That(_panel.isExpanded, Is.False, "held: not pressed again");
            SimulatedTouchscreen.EndTouch(0);
            PlayingSample.Frames(2);
            Assert.That(_panel.isExpanded, Is.False, "released: not pressed again");
            PlayingSample.Tap(TouchAt(Layout().header));
            Assert.That(_panel.isExpanded, Is.True, "a second touch opens it again");

            // A held choice, changed meanwhile by a script, is not selected again.
            Vector2 off = TouchAt(Layout().Choice(Setting.Caustics, 0));
            SimulatedTouchscreen.BeginTouch(0, off);
            PlayingSample.Frames(2);
            Assert.That(_water.caustics, Is.False);
            _water.caustics = true;
            PlayingSample.Frames(5);
            Assert.That(_water.caustics, Is.True);
            SimulatedTouchscreen.EndTouch(0);
            PlayingSample.Frames(2);
        }

        [Test]
        public void ATapOnThePanelDoesNotPlaceTheWaterButTheSameTapWithoutThePanelDoes()
        {
            PlayingSample.Tap(TouchAt(Layout().Choice(Setting.Quality, 1)));
            Assert.That(_water.quality, Is.EqualTo(WaterQuality.Medium));
            Assert.That(_tap.isPlaced, Is.False, "the tap on a button did not place the water");
            // A touch that begins on the panel's edge and ends just beside it (a tap still: within 5 px) is the panel's.
            PanelLayout layout = Layout();
            var edge = new Vector2(layout.panel.x + 1f, Screen.height - layout.Caption(Setting.Refraction).center.y);
            SimulatedTouchscreen.BeginTouch(0, edge);
            PlayingSample.Frames(2);
            SimulatedTouchscreen.EndTouch(0, edge - new Vector2(4f, 0f));
            PlayingSample.Frames(2);
            Assert.That(_panel.Covers(edge - new Vector2(4f, 0f)), Is.False, "it ended off the panel");
            Assert.That(_tap.isPlaced, Is.False, "a tap begun on the panel did not place the water");

            _panel.enabled = false;
            PlayingSample.Tap(edge);
            Assert.That(_tap.isPlaced, Is.True, "the floor is there: the same tap with the panel off places the water");
        }

        // Collapsed, the panel keeps its header where it was (under the finger) and leaves the rest of the screen free.
        [Test]
        public void TheHeaderStaysWhereItIsAndCollapsedThePanelFreesTheScreensMiddle()
        {
            Rect header = Layout().header;
            Vector2 middle = new Vector2(Screen.width * 0.5f, Screen.height * 0.5f);
            Assert.That(_panel.Covers(middle), Is.True, "expanded, the panel covers the middle of the screen");
            PlayingSample.Tap(TouchAt(header));
            Assert.That(_panel.isExpanded, Is.False);
            Assert.That(Layout().header, Is.EqualTo(header));
            Assert.That(_panel.Covers(middle), Is.False);
            PlayingSample.Tap(middle);
            Assert.That(_tap.isPlaced, Is.True, "a tap in the middle places the water once the panel is collapsed");
        }

        // The panel's layout on its own: at the right edge of the safe area, vertically centred in it, in GUI
        // coordinates; a safe area inset at the bottom (a home bar) moves the panel up on the screen.
        [Test]
        public void TheLayoutSitsAtTheSafeAreasRightEdgeInGuiCoordinates()
        {
            PanelLayout full = PanelLayout.Compute(new Rect(0f, 0f, 1080f, 2400f), 1080, 2400, 0.028f, true);
            Assert.That(full.fontSize, Is.EqualTo(30));
            Assert.That(full.panel.xMax, Is.EqualTo(1080f - 15f).Within(1e-3f));
            Assert.That(full.panel.center.y, Is.EqualTo(1200f).Within(1e-3f));
            PanelLayout inset = PanelLayout.Compute(new Rect(0f, 200f, 1080f, 2200f), 1080, 2400, 0.028f, true);
            Assert.That(inset.panel.center.y, Is.EqualTo(1100f).Within(1e-3f), "the safe area's centre, 100 px higher (GUI y down)");
            Assert.That(PanelLayout.GuiPoint(new Vector2(10f, 100f), 2400), Is.EqualTo(new Vector2(10f, 2300f)));
            Assert.That(inset.HitTest(new Vector2(inset.header.center.x, inset.header.center.y), out _, out _), Is.EqualTo(PanelLayout.Part.Header));
            Assert.That(inset.HitTest(inset.Choice(Setting.Reflection, 1).center, out Setting s, out int c), Is.EqualTo(PanelLayout.Part.Choice));
            Assert.That((s, c), Is.EqualTo((Setting.Reflection, 1)));
            Assert.That(inset.HitTest(new Vector2(inset.panel.x - 1f, inset.panel.center.y), out _, out _), Is.EqualTo(PanelLayout.Part.None));
            PanelLayout collapsed = PanelLayout.Compute(new Rect(0f, 0f, 1080f, 2400f), 1080, 2400, 0.028f, false);
            Assert.That(collapsed.HitTest(full.Choice(Setting.Quality, 0).center, out _, out _), Is.EqualTo(PanelLayout.Part.None), "no rows while collapsed");
        }
    }
}
