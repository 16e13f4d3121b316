using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using SailingPlus.ARWater.AR;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Tools.Images;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;
using Object = UnityEngine.Object;

namespace SailingPlus.ARWater.Tools.Preview
{
    // What the script does at a frame of preview --play: a touch (tap, pinch) on the simulated screen or a press on
    // the effects panel. Kind and Screen let later steps react to the same events (a tap's position, say).
    public sealed class ScriptedEvent
    {
        public int Frame;                       // the player-loop frame the event is queued before (Time.frameCount + 1)
        public string Kind;                     // "tap", "pinch", "panel"
        public string Description;
        public Vector2 Screen;                  // where on the screen (pixels, origin bottom left), for touches
        public Action<SamplePlay.LiveScene> Apply;
    }

    // Deliberate mistakes the --play test plants to show that it catches them. None in normal use.
    public enum PlayFault
    {
        None,
        TapToPlaceDisabled,     // the sample's TapToPlace component disabled: taps place nothing
        WaterMaterialMissing,   // the water's material removed before the scene starts: WaterSurface reports it
    }

    // preview --play: the sample scene (Samples~/ARWaterDemo) played in one session of the emulated engine. The
    // simulated phone (ARSimulation) supports AR, finds the preview room's floor, films it from a fixed pose (the
    // preview's default one: what TrackedPoseDriver would apply from the device pose, which the emulation has no
    // tracking for); the script taps the floor, pinches and taps each of the effects panel's choices in turn (touches on its buttons).
    // Every rendered frame draws what the live components set (PackageFrame.Session.Capture), including
    // ARCameraFeed's feed readers and ARWaterDepth's level; the sample's own scripts decide everything else.
    public static class SamplePlay
    {
        public const string ScenePath = "Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity";
        public const string PipelinePath = "Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset";
        public const float Step = 1f / 30f;
        public const double MinimumSeconds = 2.0;

        public sealed class Options
        {
            public int Width = 270, Height = 600;
            public double Seconds = 10.0;
            public int FrameEvery = 3;          // every 3rd frame of 30 fps: a 10 fps animation
            public bool Depth;                  // a phone with depth (ARCore's Depth API): ARWaterDepth decides the tier
            public CameraPose Pose = CameraPath.Default;
            public PlayFault Fault = PlayFault.None;
        }

        // The live scene the events act on.
        public sealed class LiveScene
        {
            public GameObject Water;
            public Camera Camera;
            public WaterEffectsPanel Panel;
            public TapToPlace Tap;
            public PinchToResize Pinch;
        }

        public sealed class Result
        {
            public readonly List<Image> Frames = new List<Image>();
            public readonly List<int> FrameNumbers = new List<int>();     // the player-loop frame of each image
            public readonly List<string> Log = new List<string>();        // every message and event, with its frame
            public readonly List<string> Problems = new List<string>();   // errors, exceptions, asserts and warnings logged
            public IReadOnlyList<ScriptedEvent> Events;
            public int FirstFrameWithWater = -1;                          // the first frame the water was drawn
            // Per frame written (as FrameNumbers): the sum of the squared ripple heights in WaterRipples' state (its R, a
            // measure of the waves' energy), 0 without.
            public readonly List<double> RippleEnergy = new List<double>();
            // Per frame written: how many pixels the AR planes covered (PlaneOverlay), 0 once they are hidden.
            public readonly List<int> PlanePixels = new List<int>();
            public Vector2 TapScreen;
            public PackageFrame LastFrame;                                // what the components set for the last kept frame
            public float FinalWaterScale;                                 // the water's local scale (x) at the end: the pinch's
            public double SimulatedSeconds;
        }

        public static Result Run(PreviewRenderer renderer, Options o, Action<string> progress = null)
        {
            if (!(o.Seconds >= MinimumSeconds) || o.Seconds > 600.0) throw new ArgumentException($"--play takes {MinimumSeconds:0} to 600 seconds, not {o.Seconds.ToString(CultureInfo.InvariantCulture)}");
            if (o.FrameEvery < 1) throw new ArgumentException("frames are kept every 1 or more frames");
            var result = new Result();
            int frames = (int)Math.Round(o.Seconds / Step);
            using var session = new PackageFrame.Session();

            Screen.SetSize(o.Width, o.Height);
            ARSimulation.supported = true;
            // The preview room's floor in front of its walls, as a phone would find it (PreviewScene: planks from x = -4
            // to 4 and z = -3 to 5, the left wall at x = -2.4, the back wall at z = 2.8), in session space: the XR Origin
            // sits at the world origin.
            ARSimulation.AddHorizontalSurface("Floor", new Vector3(0.8f, 0f, -0.1f), new Vector2(6.4f, 5.8f));
            // The light estimate the device measures (ARSimulation's indoor estimate) points the way the room's window
            // light shines; ARLightEstimation turns it into the scene's Directional Light, the water's main light.
            ARLightEstimationData estimate = ARSimulation.lightEstimate;
            estimate.mainLightDirection = -renderer.Scene.Light.DirectionToLight;
            ARSimulation.lightEstimate = estimate;
            UnityCamera phone = PreviewRenderer.PhoneCamera(o.Pose, o.Width, o.Height);
            // The device's projection (ARCameraBackground sets the camera's from each AR frame).
            ARSimulation.projectionMatrix = phone.Projection;
            if (o.Depth)
            {
                ARSimulation.environmentDepthSupported = true;
                // What the depth image holds is the renderer's simulated depth; the emulation needs an image to hand over.
                ARSimulation.environmentDepthTexture = new Texture2D(Math.Max(1, o.Width / 4), Math.Max(1, o.Height / 4));
            }

            AssetLoader loader = PackageFrame.Session.Loader;
            var pipeline = loader.LoadAsset<UniversalRenderPipelineAsset>(PipelinePath);
            GraphicsSettings.defaultRenderPipeline = pipeline;
            AssetLoader.LoadedScene loaded = loader.LoadScene(ScenePath);
            var scene = new LiveScene
            {
                Water = loaded.Find("AR Water") ?? throw new InvalidOperationException($"{ScenePath} has no root object 'AR Water'"),
                Camera = Camera.main ?? throw new InvalidOperationException($"{ScenePath} has no camera tagged MainCamera"),
                Panel = Object.FindAnyObjectByType<WaterEffectsPanel>(),
                Tap = Object.FindAnyObjectByType<TapToPlace>(),
                Pinch = Object.FindAnyObjectByType<PinchToResize>(),
            };
            if (scene.Panel == null || scene.Tap == null || scene.Pinch == null) throw new InvalidOperationException($"{ScenePath} lacks the effects panel, TapToPlace or PinchToResize");
            Transform origin = scene.Camera.transform.root;
            if (origin.position != Vector3.zero || origin.rotation != Quaternion.identity) throw new InvalidOperationException("the sample's XR Origin is expected at the world origin (session space = world space)");
            if (o.Fault == PlayFault.TapToPlaceDisabled) scene.Tap.enabled = false;
            var surface = scene.Water.GetComponent<WaterSurface>();
            if (o.Fault == PlayFault.WaterMaterialMissing)
            {
                surface.material = null;
                if (scene.Water.TryGetComponent(out MeshRenderer meshRenderer)) meshRenderer.sharedMaterial = null;
            }
            Pose(scene.Camera, phone);

            // The water goes where the floor under the preview's water is (the room's stills have it there).
            Vector2 tap = ScreenPoint(phone, renderer.Scene.WaterCentre);
            result.TapScreen = tap;
            var events = DefaultScript(frames, tap, o.Width);
            result.Events = events;
            var feed = scene.Camera.GetComponent<ARCameraFeed>();
            int logged = 0, next = 0;

            for (int frame = 1; frame <= frames; frame++)
            {
                while (next < events.Count && events[next].Frame <= frame)
                {
                    ScriptedEvent e = events[next++];
                    e.Apply(scene);
                    result.Log.Add(Line(frame, "event", e.Kind + ": " + e.Description));
                }
                Pose(scene.Camera, phone);
                // The frame's command buffers (WaterRipples' passes) run on the renderer's lavapipe device.
                using (renderer.Blits.Use()) session.Frame(Step);
                for (; logged < session.Log.Count; logged++)
                {
                    var entry = session.Log[logged];
                    result.Log.Add(Line(entry.Frame, entry.Type.ToString(), entry.Message));
                    if (entry.Type != LogType.Log) result.Problems.Add($"frame {entry.Frame}: {entry.Type}: {entry.Message}");
                }
                if (result.FirstFrameWithWater < 0 && surface.isReady) result.FirstFrameWithWater = frame;
                if ((frame - 1) % o.FrameEvery != 0) continue;

                PackageFrame package = session.Capture(scene.Water, scene.Camera);
                var settings = Settings(o, pipeline, feed, package);
                var camera = LiveCamera(scene.Camera, o.Width, o.Height);
                // The preview's virtual objects stand in for the sample's boats: carried with the placed water, sized with it.
                Matrix4x4 carried = package.WaterToWorld * Matrix4x4.Scale(new Vector3(package.WaterSize.x / renderer.Scene.WaterSize.x, 1f,
                    package.WaterSize.y / renderer.Scene.WaterSize.y)) * Matrix4x4.Translate(-renderer.Scene.WaterCentre);
                FrameResult r = renderer.Render(settings, camera, package, carried);
                // The AR planes the sample shows while placing (its plane prefab, ARPlaneMeshVisualizer's meshes).
                result.PlanePixels.Add(PlaneOverlay.Draw(r.Frame, scene.Camera));
                result.RippleEnergy.Add(package.RippleTexture != null ? Energy(renderer.Blits.Read(package.RippleTexture)) : 0.0);
                result.LastFrame = package;
                result.Frames.Add(r.Frame);
                result.FrameNumbers.Add(frame);
                progress?.Invoke($"frame {frame}/{frames}, t = {Time.timeAsDouble.ToString("0.00", CultureInfo.InvariantCulture)} s, {settings.Effects}, {Describe(package)}, {r.TotalMilliseconds:0} ms");
            }
            result.SimulatedSeconds = Time.timeAsDouble;
            result.FinalWaterScale = scene.Water.transform.localScale.x;
            return result;
        }

        static double Energy(float[] rgba)
        {
            double sum = 0;
            for (int i = 0; i < rgba.Length; i += 4) sum += (double)rgba[i] * rgba[i];
            return sum;
        }

        // The default script: a tap on the floor at `tap` once the floor is found, a pinch that makes the water about
        // 1.3 times larger, then every choice of the effects panel in turn, spread over the rest of the run (the panel hidden
        // by its header before the tap, shown again before its choices).
        public static List<ScriptedEvent> DefaultScript(int frames, Vector2 tap, int screenWidth)
        {
            var events = new List<ScriptedEvent>();
            // The effects panel first hidden by its header, as a user would to see the floor behind it (expanded, it
            // covers the middle of the screen), and shown again after the ring.
            events.Add(new ScriptedEvent { Frame = 5, Kind = "panel", Description = "Water effects: hide (finger 3 down and up on the panel's header)",
                Apply = s => PressPanelHeader(s.Panel) });
            int tapFrame = 15;
            events.Add(new ScriptedEvent { Frame = tapFrame, Kind = "tap", Screen = tap, Description = $"finger 0 down at ({tap.x:0}, {tap.y:0})",
                Apply = s => SimulatedTouchscreen.BeginTouch(0, tap) });
            events.Add(new ScriptedEvent { Frame = tapFrame + 2, Kind = "tap", Screen = tap, Description = "finger 0 up: a tap on the floor",
                Apply = s => SimulatedTouchscreen.EndTouch(0, tap) });

            int pinchFrame = tapFrame + 8;
            const int moves = 10;
            // Fingers at least 60 px apart: PinchToResize ignores pinches that start closer than 40.
            float start = Mathf.Max(0.12f * screenWidth, 30f), end = 1.3f * start;
            Vector2 Finger(int side, float half) => tap + new Vector2(side * half, 0f);
            events.Add(new ScriptedEvent { Frame = pinchFrame, Kind = "pinch", Screen = tap, Description = $"fingers 1 and 2 down {2f * start:0} px apart",
                Apply = s => { SimulatedTouchscreen.BeginTouch(1, Finger(-1, start)); SimulatedTouchscreen.BeginTouch(2, Finger(1, start)); } });
            for (int i = 1; i <= moves; i++)
            {
                float half = start + (end - start) * i / moves;
                events.Add(new ScriptedEvent { Frame = pinchFrame + 1 + i, Kind = "pinch", Screen = tap, Description = $"fingers {2f * half:0} px apart",
                    Apply = s => { SimulatedTouchscreen.MoveTouch(1, Finger(-1, half)); SimulatedTouchscreen.MoveTouch(2, Finger(1, half)); } });
            }
            int pinchEnd = pinchFrame + moves + 2;
            events.Add(new ScriptedEvent { Frame = pinchEnd, Kind = "pinch", Screen = tap, Description = "fingers 1 and 2 up",
                Apply = s => { SimulatedTouchscreen.EndTouch(1); SimulatedTouchscreen.EndTouch(2); } });

            // A tap on the placed water, off its centre: TapToPlace drops a ring there (WaterRipples.Drop) instead of
            // moving the water; the ring spreads, meets the edges and fades while the panel is pressed.
            Vector2 ring = tap + new Vector2(0.06f * screenWidth, 0f);
            int ringFrame = pinchEnd + 3;
            events.Add(new ScriptedEvent { Frame = ringFrame, Kind = "ring", Screen = ring, Description = $"finger 0 down on the water at ({ring.x:0}, {ring.y:0})",
                Apply = s => SimulatedTouchscreen.BeginTouch(0, ring) });
            events.Add(new ScriptedEvent { Frame = ringFrame + 2, Kind = "ring", Screen = ring, Description = "finger 0 up: a tap on the placed water",
                Apply = s => SimulatedTouchscreen.EndTouch(0, ring) });

            events.Add(new ScriptedEvent { Frame = ringFrame + 5, Kind = "panel", Description = "Water effects: show (finger 3 down and up on the panel's header)",
                Apply = s => PressPanelHeader(s.Panel) });

            // Each effect off and on again (the reflection through its three modes), then the quality tiers: taps on the
            // panel's buttons.
            var presses = new (WaterEffectsPanel.Setting Setting, int Choice, string Name)[]
            {
                (WaterEffectsPanel.Setting.Distortion, 0, "Distortion: Off"), (WaterEffectsPanel.Setting.Distortion, 1, "Distortion: On"),
                (WaterEffectsPanel.Setting.Refraction, 0, "Refraction: Off"), (WaterEffectsPanel.Setting.Refraction, 1, "Refraction: On"),
                (WaterEffectsPanel.Setting.Reflection, 2, "Reflection: Analytic"), (WaterEffectsPanel.Setting.Reflection, 0, "Reflection: Off"),
                (WaterEffectsPanel.Setting.Reflection, 1, "Reflection: Planar"),
                (WaterEffectsPanel.Setting.Caustics, 0, "Caustics: Off"), (WaterEffectsPanel.Setting.Caustics, 1, "Caustics: On"),
                (WaterEffectsPanel.Setting.Quality, 0, "Quality: Low"), (WaterEffectsPanel.Setting.Quality, 2, "Quality: High"),
            };
            int first = ringFrame + 8, last = Math.Max(first, frames - 6);
            for (int i = 0; i < presses.Length; i++)
            {
                var p = presses[i];
                int frame = first + (int)Math.Round((double)(last - first) * i / Math.Max(1, presses.Length - 1));
                events.Add(new ScriptedEvent { Frame = frame, Kind = "panel", Description = p.Name + " (finger 3 down and up on the panel's button)",
                    Apply = s => PressPanel(s.Panel, p.Setting, p.Choice) });
            }
            return events;
        }

        // A tap on a choice's button or the header where the panel draws it now (its layout, GUI origin top left, in touch
        // coordinates: origin bottom left); the panel presses it through the Input System when the touch begins.
        static void PressPanel(WaterEffectsPanel panel, WaterEffectsPanel.Setting setting, int choice) => TapGui(Layout(panel).Choice(setting, choice));

        static void PressPanelHeader(WaterEffectsPanel panel) => TapGui(Layout(panel).header);

        static PanelLayout Layout(WaterEffectsPanel panel) => PanelLayout.Compute(Screen.safeArea, Screen.width, Screen.height, panel.textSize, panel.isExpanded);

        static void TapGui(Rect button)
        {
            var at = new Vector2(button.center.x, Screen.height - button.center.y);
            SimulatedTouchscreen.BeginTouch(3, at);
            SimulatedTouchscreen.EndTouch(3, at);
        }

        // The frame's settings where the live scene has them: the URP asset's textures, ARCameraFeed's scale,
        // PlanarReflection's texture scale, ARWaterDepth's level and the water's toggles.
        static FrameSettings Settings(Options o, UniversalRenderPipelineAsset pipeline, ARCameraFeed feed, PackageFrame package)
        {
            var effects = package.Effects.Clone();
            effects.Water = package.WaterDrawn;
            effects.VirtualObjects = package.WaterDrawn;
            return new FrameSettings
            {
                Width = o.Width, Height = o.Height, Time = Time.timeAsDouble, Pose = o.Pose, Effects = effects,
                OpaqueTexture = pipeline.supportsCameraOpaqueTexture, DepthTexture = pipeline.supportsCameraDepthTexture,
                CameraFeedScale = feed != null ? feed.scale : 0.5f, ReflectionScale = package.ReflectionScale,
                EnvironmentDepth = package.DepthLevel,
            };
        }

        // The device pose, as TrackedPoseDriver applies it to the AR camera before the frame.
        static void Pose(Camera camera, UnityCamera phone) => camera.transform.SetPositionAndRotation(phone.Position, phone.Rotation);

        // The AR camera as the frame left it: its pose, the projection ARCameraBackground set, its clip planes.
        static UnityCamera LiveCamera(Camera camera, int width, int height)
            => new UnityCamera(camera.transform.position, camera.transform.rotation, camera.projectionMatrix, camera.nearClipPlane, camera.farClipPlane, width, height);

        // Where a world point shows on the screen in touch coordinates (pixels, origin bottom left).
        static Vector2 ScreenPoint(UnityCamera camera, Vector3 world)
        {
            Vector2 image = camera.WorldToImagePixel(world) ?? throw new InvalidOperationException("the water's place is behind the camera");
            return new Vector2(image.x, camera.PixelHeight - image.y);
        }

        static string Describe(PackageFrame p) => p.MainLightDirection is Vector3 d
            ? $"main light towards ({d.x:0.00}, {d.y:0.00}, {d.z:0.00}), colour ({p.MainLightColor.x:0.00}, {p.MainLightColor.y:0.00}, {p.MainLightColor.z:0.00})"
            : "no main light";

        static string Line(int frame, string what, string text)
            => $"frame {frame,4} (t = {(frame * (double)Step).ToString("0.000", CultureInfo.InvariantCulture)} s) {what}: {text}";
    }
}
