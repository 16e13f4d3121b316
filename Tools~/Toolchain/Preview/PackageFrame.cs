using System;
using System.Collections.Generic;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using Object = UnityEngine.Object;
using UMaterial = UnityEngine.Material;
using SailingPlus.ARWater.AR;

namespace SailingPlus.ARWater.Tools.Preview
{
    // The package's components decide a preview frame: the package's prefab (Prefabs/ARWater.prefab) instantiated on the
    // emulated engine with the frame's settings as its components' own settings, under an AR camera posed as the
    // simulated phone, played to the frame's time. What WaterSurface, PlanarReflection, BackgroundPlane and
    // CausticsPlane set (materials, keywords, the mirrored camera, the background plane's pose) is what the preview
    // then draws; the preview supplies only the room, the camera image and the Vulkan renderer.
    public sealed class PackageFrame
    {
        const string Prefab = "Prefabs/ARWater.prefab";
        const float Step = 1f / 30f;
        static AssetLoader s_Loader;

        // A camera the pipeline rendered this frame, as URP had it (matrices, target, culling).
        public sealed class RenderedCamera
        {
            public Camera Camera;
            public Matrix4x4 WorldToCamera, Projection;
            public Vector3 Position;
            public int Width, Height;
            public bool InvertCulling;
        }

        public UMaterial Water;                   // WaterSurface.runtimeMaterial as the AR camera rendered with it
        public UMaterial Caustics;                // CausticsPlane.runtimeMaterial (drawn only in the plane mode)
        public bool CausticsPlaneDrawn;
        public Matrix4x4 CausticsTransform;
        public ReflectionDecision Reflection;
        public RenderedCamera Mirror;            // the reflection camera, when it rendered
        public Pose BackgroundPose;              // the background plane as BackgroundPlane placed it for that camera
        public Vector2 BackgroundSize;
        public CameraFeedReaders FeedReaders;    // what reported reading the camera feed while the cameras rendered
        public RenderTexture RippleTexture;      // WaterRipples.texture (FrameSettings.Ripples), drawn on lavapipe by LavapipeBlits
        public Vector3 BoatOffset;               // how far the ripples' boat is from its placement at the frame's time
        public double RippleMilliseconds;        // lavapipe time of the ripples' command buffer of the frame itself
        public int RippleStepPasses, RippleSourcePasses;   // the ripple shader's passes that frame ran
        public readonly List<string> Log = new List<string>();

        sealed class Recorder : RenderLoop.ICameraRenderer
        {
            public readonly List<RenderedCamera> Cameras = new List<RenderedCamera>();

            public void Render(Camera camera, object rendererData)
            {
                RenderTexture target = camera.targetTexture;
                Cameras.Add(new RenderedCamera
                {
                    Camera = camera,
                    WorldToCamera = camera.worldToCameraMatrix,
                    Projection = camera.projectionMatrix,
                    Position = camera.transform.position,
                    Width = target != null ? target.width : camera.pixelWidth,
                    Height = target != null ? target.height : camera.pixelHeight,
                    InvertCulling = GL.invertCulling,
                });
            }
        }

        static AssetLoader Loader => s_Loader ??= EmulatedPackage.NewLoader();

        public static PackageFrame Play(FrameSettings s, UnityCamera phone, Vector3 waterCentre, Vector2 waterSize, bool depthTexture,
            ShaderPass waterPass, ShaderPass causticsPass, LavapipeBlits blits = null, Vector3 boatPlacement = default)
        {
            if (s.Ripples != null && blits == null) throw new ArgumentException("ripples need LavapipeBlits to run their shader", nameof(blits));
            var frame = new PackageFrame();
            var recorder = new Recorder();
            Action<LogType, string, Object> log = (type, message, context) => frame.Log.Add(type + ": " + message);
            RenderLoop.ICameraRenderer savedRenderer = RenderLoop.cameraRenderer;
            Engine.Reset();
            PlayModeEntry.Enter();
            Logging.written += log;
            try
            {
                Screen.SetSize(s.Width, s.Height);
                var rendererData = ScriptableObject.CreateInstance<UniversalRendererData>();
                UniversalRenderPipelineAsset pipeline = UniversalRenderPipelineAsset.Create(rendererData);
                pipeline.supportsCameraOpaqueTexture = s.OpaqueTexture;
                pipeline.supportsCameraDepthTexture = depthTexture;
                GraphicsSettings.defaultRenderPipeline = pipeline;

                GameObject waterObject = Object.Instantiate(Loader.LoadPrefabAsset(Prefab));
                waterObject.SetActive(false);
                Configure(waterObject, s, waterCentre, waterSize, waterPass, causticsPass);

                var cameraObject = new GameObject("AR Camera", typeof(Camera), typeof(UniversalAdditionalCameraData)) { tag = "MainCamera" };
                var camera = cameraObject.GetComponent<Camera>();
                cameraObject.transform.SetPositionAndRotation(phone.Position, phone.Rotation);
                camera.nearClipPlane = phone.Near;
                camera.farClipPlane = phone.Far;
                camera.projectionMatrix = phone.Projection;
                // The preview stands in for ARWaterDepth here: the level it would publish for this camera.
                EnvironmentDepth.Publish(cameraObject, camera, s.EnvironmentDepth);

                WaterRipples ripples = null;
                GameObject boat = null;
                if (s.Ripples != null)
                {
                    ripples = waterObject.AddComponent<WaterRipples>();
                    ripples.shader = Loader.LoadAsset<Shader>("Shaders/WaterRipples.shader");
                    boat = new GameObject("Ripples boat", typeof(RippleSource));
                }
                waterObject.SetActive(true);
                RenderLoop.cameraRenderer = recorder;
                int rendered;
                if (s.Ripples == null)
                {
                    // Two frames: the components start and register, then the frame at the settings' time (exactly, in
                    // double: the water clock reads Time.timeAsDouble).
                    PlayerLoop.time = Math.Max(0.0, s.Time - 2.0 * Step);
                    PlayerLoop.Frame(Step);
                    recorder.Cameras.Clear();
                    PlayerLoop.time = s.Time - Step;
                    rendered = Time.frameCount + 1;
                    PlayerLoop.Frame(Step);
                }
                else
                {
                    // The history from time 0 at 30 fps, its command buffers run on lavapipe: the boat moves before each
                    // frame (its RippleSource measures the move in Update), drops are made between frames, as a tap's.
                    using (blits.Use())
                    {
                        int frames = Math.Max(2, (int)Math.Round(s.Time / Step));
                        int dropped = 0;
                        PlayerLoop.time = s.Time - frames * Step;
                        for (int f = 0; f < frames; f++)
                        {
                            double at = PlayerLoop.time + Step;
                            boat.transform.position = boatPlacement + s.Ripples.Offset(at);
                            for (; dropped < s.Ripples.Drops.Count && s.Ripples.Drops[dropped].time <= at; dropped++)
                                ripples.Drop(s.Ripples.Drops[dropped].point, s.Ripples.Drops[dropped].height);
                            double ms = blits.ExecuteMilliseconds;
                            int steps = Count(blits, "ARWaterRippleStep"), sources = Count(blits, "ARWaterRippleSources");
                            if (f == frames - 1) recorder.Cameras.Clear();
                            PlayerLoop.Frame(Step);
                            frame.RippleMilliseconds = blits.ExecuteMilliseconds - ms;
                            frame.RippleStepPasses = Count(blits, "ARWaterRippleStep") - steps;
                            frame.RippleSourcePasses = Count(blits, "ARWaterRippleSources") - sources;
                        }
                        rendered = Time.frameCount;
                        PlayerLoop.time = s.Time;
                    }
                    frame.RippleTexture = ripples.texture;
                    frame.BoatOffset = s.Ripples.Offset(s.Time);
                }

                var water = waterObject.GetComponent<WaterSurface>();
                var reflection = waterObject.GetComponent<PlanarReflection>();
                var caustics = waterObject.GetComponentInChildren<CausticsPlane>(true);
                var background = waterObject.GetComponentInChildren<BackgroundPlane>(true);
                frame.Water = water.runtimeMaterial != null ? new UMaterial(water.runtimeMaterial) : null;
                frame.Reflection = reflection.lastDecision;
                foreach (RenderedCamera c in recorder.Cameras)
                    if (PlanarReflection.IsReflectionCamera(c.Camera)) frame.Mirror = c;
                if (frame.Reflection != ReflectionDecision.Render) frame.Mirror = null;
                if (caustics != null)
                {
                    frame.Caustics = caustics.runtimeMaterial != null ? new UMaterial(caustics.runtimeMaterial) : null;
                    frame.CausticsPlaneDrawn = caustics.isActive;
                    Transform t = caustics.transform;
                    frame.CausticsTransform = Matrix4x4.TRS(t.position, t.rotation, Vector3.one);
                }
                if (background != null)
                {
                    Transform t = background.transform;
                    frame.BackgroundPose = new Pose(t.position, t.rotation);
                    frame.BackgroundSize = new Vector2(t.lossyScale.x, t.lossyScale.y);
                }
                frame.FeedReaders = CameraFeedDemand.lastFrame == rendered ? CameraFeedDemand.lastReaders : CameraFeedReaders.None;
                return frame;
            }
            finally
            {
                Logging.written -= log;
                RenderLoop.cameraRenderer = savedRenderer;
            }
        }

        static int Count(LavapipeBlits blits, string pass) => blits.PassCounts.TryGetValue(pass, out int n) ? n : 0;

        // The frame's settings as the components' own: the water's toggles, its material (a copy with the overrides),
        // the reflection's, the background plane's and the caustics plane's settings.
        static void Configure(GameObject waterObject, FrameSettings s, Vector3 centre, Vector2 size, ShaderPass waterPass, ShaderPass causticsPass)
        {
            waterObject.transform.position = centre;
            var water = waterObject.GetComponent<WaterSurface>();
            water.size = size;
            Effects e = s.Effects;
            water.distortion = e.Distortion;
            water.refraction = e.Refraction;
            water.reflection = e.Reflection;
            water.caustics = e.Caustics;
            water.causticsTarget = e.CausticsTarget;
            UMaterial template = water.material != null ? water.material : waterObject.GetComponent<MeshRenderer>().sharedMaterial;
            water.material = WithOverrides(template, s.Water, waterPass);

            var reflection = waterObject.GetComponent<PlanarReflection>();
            reflection.textureScale = s.ReflectionScale;
            reflection.clipPlaneOffset = s.ClipPlaneOffset;
            reflection.backgroundRadius = s.BackgroundRadius;
            reflection.backgroundHeight = s.BackgroundHeight;

            var background = waterObject.GetComponentInChildren<BackgroundPlane>(true);
            if (background != null) background.minimumSize = s.BackgroundMinimumSize;
            var caustics = waterObject.GetComponentInChildren<CausticsPlane>(true);
            if (caustics != null)
            {
                caustics.depth = s.CausticsDepth;
                UMaterial plane = caustics.material != null ? caustics.material : caustics.GetComponent<MeshRenderer>().sharedMaterial;
                if (plane != null && s.Caustics.Count > 0) caustics.material = WithOverrides(plane, s.Caustics, causticsPass);
            }
        }

        // The overrides as the material inspector applies them: the values, and the keywords of their drawers
        // ([Toggle(K)], [ToggleOff(K)], [KeywordEnum(...)]), which Unity's inspector sets and a script's SetFloat does not.
        static UMaterial WithOverrides(UMaterial template, Dictionary<string, float[]> overrides, ShaderPass pass)
        {
            var copy = new UMaterial(template);
            foreach (KeyValuePair<string, float[]> o in overrides)
            {
                float[] v = o.Value;
                if (v.Length == 1) copy.SetFloat(o.Key, v[0]);
                else copy.SetVector(o.Key, new Vector4(v[0], v.Length > 1 ? v[1] : 0f, v.Length > 2 ? v[2] : 0f, v.Length > 3 ? v[3] : 0f));
                if (pass.Properties.TryGetValue(o.Key, out var property)) ApplyDrawerKeywords(copy, property, v[0]);
            }
            return copy;
        }

        static void ApplyDrawerKeywords(UMaterial material, SailingPlus.ARWater.Tools.Shaders.ShaderLabProperty property, float value)
        {
            foreach (string attribute in property.Attributes)
            {
                var m = System.Text.RegularExpressions.Regex.Match(attribute, @"^(Toggle|ToggleOff|KeywordEnum)\s*\((.*)\)$");
                if (!m.Success) continue;
                string[] args = m.Groups[2].Value.Split(',');
                for (int i = 0; i < args.Length; i++) args[i] = args[i].Trim();
                switch (m.Groups[1].Value)
                {
                    case "Toggle" when args[0].Length > 0:
                        if (value != 0f) material.EnableKeyword(args[0]); else material.DisableKeyword(args[0]);
                        break;
                    case "ToggleOff" when args[0].Length > 0:
                        if (value == 0f) material.EnableKeyword(args[0]); else material.DisableKeyword(args[0]);
                        break;
                    case "KeywordEnum":
                        int index = Math.Clamp((int)Math.Round(value), 0, args.Length - 1);
                        for (int i = 0; i < args.Length; i++)
                        {
                            string keyword = (property.Name + "_" + args[i]).ToUpperInvariant();
                            if (i == index) material.EnableKeyword(keyword); else material.DisableKeyword(keyword);
                        }
                        break;
                }
            }
        }
    }
}
