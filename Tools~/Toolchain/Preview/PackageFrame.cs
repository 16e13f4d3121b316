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
    // What the package's components set for one frame, read from the live engine: the materials, keywords, the
    // mirrored camera, the background plane's pose, the water's placement. The stills (Play) make one short engine
    // session per frame with the package's prefab (Prefabs/ARWater.prefab) configured from the frame's settings,
    // under an AR camera posed as the simulated phone, played to the frame's time; preview --play (SamplePlay)
    // captures every frame of one session of the sample scene. What WaterSurface, PlanarReflection, BackgroundPlane
    // and CausticsPlane set is what the preview then draws; the preview supplies only the room, the camera image
    // and the Vulkan renderer.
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

        public bool WaterDrawn;                   // WaterSurface.isReady: it draws (before a tap, or without a material: not)
        public Matrix4x4 WaterToWorld;            // the water's transform (where a tap placed it, as a pinch scaled it)
        public Vector2 WaterSize;                 // WaterSurface.size: the water's mesh in its own units
        public Vector2 WaterWorldSize;            // WaterSurface.worldSize: its extent in metres
        public Effects Effects;                   // WaterSurface.effects: what runs of what the effects panel chose
        public EnvironmentDepthLevel DepthLevel;        // what ARWaterDepth (or the stills, standing in for it) published for the AR camera
        public float ReflectionScale;             // PlanarReflection.textureScale
        public Vector2Int ReflectionFullSize;     // the full reflection texture for the AR camera, as PlanarReflection sizes it
        public UnityEngine.Experimental.Rendering.GraphicsFormat ReflectionFormat; // PlanarReflection.textureFormat (None before it first rendered)
        public UMaterial Water;                   // WaterSurface.runtimeMaterial as the AR camera rendered with it
        public UMaterial Caustics;                // CausticsPlane.runtimeMaterial (drawn only in the plane mode)
        public bool CausticsPlaneDrawn;
        public Matrix4x4 CausticsTransform;       // the caustics quad's position and rotation
        public Vector2 CausticsSize;              // and its extent in metres
        public ReflectionDecision Reflection;
        public RenderedCamera Mirror;            // the reflection camera, when it rendered
        public Pose BackgroundPose;              // the background plane as BackgroundPlane placed it for that camera
        public Vector2 BackgroundSize;
        public CameraFeedReaders FeedReaders;    // what reported reading the camera feed while the cameras rendered
        // URP's main light as the scene has it (preview --play: the Directional Light ARLightEstimation drives): the
        // direction towards it and its linear colour times intensity. Null where the scene has no directional light
        // (the stills: the preview lights the water with the room's light).
        public Vector3? MainLightDirection;
        public Vector3 MainLightColor;
        // EnvironmentDepthImage's globals as the water read them (the vectors; the texture is the preview's depth image).
        public bool DepthImagePublished;
        public readonly Dictionary<string, float[]> DepthImageGlobals = new Dictionary<string, float[]>(StringComparer.Ordinal);
        public RenderTexture RippleTexture;      // WaterRipples.texture (FrameSettings.Ripples), drawn on lavapipe by LavapipeBlits
        public Vector3 BoatOffset;               // how far the ripples' boat is from its placement at the frame's time
        public double RippleMilliseconds;        // lavapipe time of the ripples' command buffer of the frame itself
        public int RippleStepPasses, RippleSourcePasses;   // the ripple shader's passes that frame ran
        public readonly List<string> Log = new List<string>();   // what the session logged up to this frame

        // The cameras the emulated pipeline renders in a frame, recorded instead of drawn (the preview draws them).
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

        // One emulated engine session in Play Mode, or in Edit Mode (the engine reset first): every message logged, and
        // the cameras each frame rendered. Disposing it stops listening and puts back the camera renderer it replaced.
        public sealed class Session : IDisposable
        {
            readonly Recorder _recorder = new Recorder();
            readonly RenderLoop.ICameraRenderer _savedRenderer;
            readonly Action<LogType, string, Object> _log;
            int _rendered = -1;

            public readonly List<(int Frame, LogType Type, string Message)> Log = new List<(int, LogType, string)>();

            public Session(bool playMode = true)
            {
                _savedRenderer = RenderLoop.cameraRenderer;
                Engine.Reset();
                if (playMode) PlayModeEntry.Enter();
                else Engine.isPlaying = false;
                _log = (type, message, context) => Log.Add((Time.frameCount, type, message));
                Logging.written += _log;
                RenderLoop.cameraRenderer = _recorder;
            }

            public static AssetLoader Loader => s_Loader ??= EmulatedPackage.NewLoader();

            // One player-loop frame; what it rendered is what Capture reads.
            public void Frame(float step)
            {
                _recorder.Cameras.Clear();
                _rendered = Time.frameCount + 1;
                PlayerLoop.Frame(step);
            }

            // What the components under waterObject set for arCamera in the last frame.
            public PackageFrame Capture(GameObject waterObject, Camera arCamera)
            {
                var frame = new PackageFrame();
                foreach (var entry in Log) frame.Log.Add(entry.Type + ": " + entry.Message);
                var water = waterObject.GetComponent<WaterSurface>();
                var reflection = waterObject.GetComponent<PlanarReflection>();
                var caustics = waterObject.GetComponentInChildren<CausticsPlane>(true);
                var background = waterObject.GetComponentInChildren<BackgroundPlane>(true);
                // WaterRipples' state as its passes left it (the scene's own WaterRipples: the sample's in --play).
                if (waterObject.TryGetComponent(out WaterRipples waterRipples) && waterRipples.isRunning) frame.RippleTexture = waterRipples.texture;
                frame.WaterDrawn = water.isReady;
                frame.WaterToWorld = water.transform.localToWorldMatrix;
                frame.WaterSize = water.size;
                frame.WaterWorldSize = water.worldSize;
                // What runs: the toggles as the quality tier caps them.
                WaterEffects runs = water.effects;
                frame.Effects = new Effects
                {
                    Distortion = runs.distortion, Refraction = runs.refraction, Reflection = runs.reflection,
                    Caustics = runs.caustics, CausticsTarget = water.causticsTarget,
                };
                frame.DepthLevel = EnvironmentDepth.For(arCamera);
                frame.ReflectionScale = reflection.textureScale;
                frame.ReflectionFullSize = ReflectionTextureSize.Compute(arCamera.pixelWidth, arCamera.pixelHeight,
                    ReflectionTextureRules.EffectiveScale(reflection.textureScale, runs.maximumReflectionScale));
                frame.Water = water.runtimeMaterial != null ? new UMaterial(water.runtimeMaterial) : null;
                frame.Reflection = reflection.lastDecision;
                frame.ReflectionFormat = reflection.textureFormat;
                foreach (RenderedCamera c in _recorder.Cameras)
                    if (PlanarReflection.IsReflectionCamera(c.Camera)) frame.Mirror = c;
                if (frame.Reflection != ReflectionDecision.Render) frame.Mirror = null;
                if (caustics != null)
                {
                    frame.Caustics = caustics.runtimeMaterial != null ? new UMaterial(caustics.runtimeMaterial) : null;
                    frame.CausticsPlaneDrawn = caustics.isActive;
                    Transform t = caustics.transform;
                    frame.CausticsTransform = Matrix4x4.TRS(t.position, t.rotation, Vector3.one);
                    // The plane's mesh spans the water's world size (CausticsPlacement.MeshSize undoes its own scale).
                    frame.CausticsSize = water.worldSize;
                }
                if (background != null)
                {
                    Transform t = background.transform;
                    frame.BackgroundPose = new Pose(t.position, t.rotation);
                    frame.BackgroundSize = new Vector2(t.lossyScale.x, t.lossyScale.y);
                }
                frame.FeedReaders = CameraFeedDemand.lastFrame == _rendered ? CameraFeedDemand.lastReaders : CameraFeedReaders.None;
                frame.DepthImagePublished = EnvironmentDepthImage.isAvailable;
                foreach (var (name, id) in new[] { ("_ARWaterEnvironmentDepthU", ShaderIDs.EnvironmentDepthU), ("_ARWaterEnvironmentDepthV", ShaderIDs.EnvironmentDepthV),
                             ("_ARWaterEnvironmentDepthParams", ShaderIDs.EnvironmentDepthParams) })
                {
                    Vector4 v = Shader.GetGlobalVector(id);
                    frame.DepthImageGlobals[name] = new[] { v.x, v.y, v.z, v.w };
                }
                Light sun = MainLight();
                if (sun != null)
                {
                    // Light.color is gamma-space; with lightsUseLinearIntensity (URP sets it) the shader's colour is
                    // color.linear * intensity (VisibleLight.finalColor, "light color multiplied by intensity").
                    if (sun.useColorTemperature) throw new NotSupportedException($"the preview does not model the colour temperature of '{sun.name}'");
                    Color c = sun.color.linear * sun.intensity;
                    frame.MainLightDirection = -sun.transform.forward;
                    frame.MainLightColor = new Vector3(c.r, c.g, c.b);
                }
                return frame;
            }

            // URP's main light: RenderSettings.sun where it is an enabled directional light, else the brightest
            // enabled directional light (UniversalRenderPipeline.GetMainLightIndex).
            static Light MainLight()
            {
                Light sun = RenderSettings.sun;
                if (sun != null && sun.isActiveAndEnabled && sun.type == LightType.Directional) return sun;
                Light brightest = null;
                foreach (Light l in Object.FindObjectsByType<Light>(FindObjectsSortMode.None))
                    if (l.isActiveAndEnabled && l.type == LightType.Directional && (brightest == null || l.intensity > brightest.intensity)) brightest = l;
                return brightest;
            }

            public void Dispose()
            {
                Logging.written -= _log;
                RenderLoop.cameraRenderer = _savedRenderer;
            }
        }

        public static PackageFrame Play(FrameSettings s, UnityCamera phone, Vector3 waterCentre, Vector2 waterSize, bool depthTexture,
            ShaderPass waterPass, ShaderPass causticsPass, LavapipeBlits blits = null, Vector3 boatPlacement = default)
        {
            if (s.Ripples != null && blits == null) throw new ArgumentException("ripples need LavapipeBlits to run their shader", nameof(blits));
            using var session = new Session(playMode: !s.EditMode);
            Screen.SetSize(s.Width, s.Height);
            var rendererData = ScriptableObject.CreateInstance<UniversalRendererData>();
            UniversalRenderPipelineAsset pipeline = UniversalRenderPipelineAsset.Create(rendererData);
            pipeline.supportsCameraOpaqueTexture = s.OpaqueTexture;
            pipeline.supportsCameraDepthTexture = depthTexture;
            GraphicsSettings.defaultRenderPipeline = pipeline;

            GameObject waterObject = Object.Instantiate(Session.Loader.LoadPrefabAsset(Prefab));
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
            // And the depth image it publishes at the DepthTexture level: the preview's is screen-aligned (the
            // identity display transform, as the preview's background samples it), its camera unscaled.
            if (s.EnvironmentDepth == EnvironmentDepthLevel.DepthTexture && s.Fault != PlantedFault.DepthImageWithheld)
                EnvironmentDepthImage.Publish(cameraObject, new Texture2D(1, 1), Matrix4x4.identity,
                    EnvironmentDepthImage.ForwardScale(cameraObject.transform.localToWorldMatrix));

            WaterRipples ripples = null;
            GameObject boat = null;
            if (s.Ripples != null)
            {
                ripples = waterObject.AddComponent<WaterRipples>();
                ripples.shader = Session.Loader.LoadAsset<Shader>("Shaders/WaterRipples.shader");
                boat = new GameObject("Ripples boat", typeof(RippleSource));
            }
            waterObject.SetActive(true);
            if (s.Ripples == null)
            {
                // Two frames: the components start and register, then the frame at the settings' time (exactly, in
                // double: the water clock reads Time.timeAsDouble).
                PlayerLoop.time = Math.Max(0.0, s.Time - 2.0 * Step);
                session.Frame(Step);
                PlayerLoop.time = s.Time - Step;
                session.Frame(Step);
                return session.Capture(waterObject, camera);
            }

            // The history from time 0 at 30 fps, its command buffers run on lavapipe: the boat moves before each
            // frame (its RippleSource measures the move in Update), drops are made between frames, as a tap's.
            double rippleMs = 0;
            int stepPasses = 0, sourcePasses = 0;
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
                    session.Frame(Step);
                    rippleMs = blits.ExecuteMilliseconds - ms;
                    stepPasses = Count(blits, "ARWaterRippleStep") - steps;
                    sourcePasses = Count(blits, "ARWaterRippleSources") - sources;
                }
                PlayerLoop.time = s.Time;
            }
            PackageFrame frame = session.Capture(waterObject, camera);
            frame.RippleMilliseconds = rippleMs;
            frame.RippleStepPasses = stepPasses;
            frame.RippleSourcePasses = sourcePasses;
            frame.RippleTexture = ripples.texture;
            frame.BoatOffset = s.Ripples.Offset(s.Time);
            return frame;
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
