using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using SailingPlus.ARWater.Tools.Emulation;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Preview.Scene;
using SailingPlus.ARWater.Tools.Shaders;
using SailingPlus.ARWater.Tools.Vulkan;
using UnityEngine;
using NVector4 = System.Numerics.Vector4;
using Material = SailingPlus.ARWater.Tools.Preview.Material;

namespace SailingPlus.ARWater.Tools.Preview
{
    // Renders the AR frame as the package renders it in Unity (URP forward, Vulkan conventions, see UnityCamera),
    // on lavapipe, with the package's own .shader code compiled by the toolchain:
    //  0. the simulated phone camera films the procedural room (PreviewWorld + Sensor: the "camera image");
    //  1. ARCameraFeed (Application.onBeforeRender): reduced copy of the camera image -> _ARWaterCameraFeedTex;
    //  2. PlanarReflection (beginCameraRendering): the water's _BackgroundPlane/U/V (the background quad's plane and
    //     UV layout, for the analytic tier); the mirrored camera with the water as
    //     oblique near plane renders the virtual objects and the orbiting background plane (BackgroundPlane.shader)
    //     with inverted culling into _ReflectionTex (ReflectionTextureSize);
    //  3. the main camera: AR background (the camera image), opaques, the caustics plane (queue AlphaTest),
    //     URP's opaque-texture copy, then the water (queue Transparent), then the final blit to the screen.
    // Each numbered step is submitted on its own, so FrameResult.Timings has per-pass device times.
    public sealed class PreviewRenderer : IDisposable
    {
        // The preview's own layers: float.
        const TextureFormat ColorFormat = TextureFormat.Rgba16Float;
        // The main camera's target and URP's opaque copy of it: the sample's URP asset has HDR off, so URP 17.0.4 renders
        // into SystemInfo.GetGraphicsFormat(DefaultFormat.LDR) (UniversalRenderPipelineCore.MakeRenderTextureGraphicsFormat),
        // R8G8B8A8_SRGB in a Linear project; the opaque texture copies the camera target's format.
        const TextureFormat CameraColorFormat = TextureFormat.Rgba8Srgb;
        const TextureFormat DepthFormat = TextureFormat.Depth32Float;

        public static string ShaderFolder => Path.Combine(RepoPaths.Tools, "Toolchain", "Preview", "Shaders");

        sealed class PipelineEntry
        {
            public GraphicsPipeline Pipeline;
            public CompiledVariant Variant;
        }

        sealed class Targets : IDisposable
        {
            public int Width, Height, Supersampling;
            public GpuTexture WorldColor, WorldDepth, CameraImage, Feed, Reflection, ReflectionDepth, Color, Depth, Opaque, Output, CausticsLayer;
            // The depth tier (FrameSettings.EnvironmentDepth): ARCore's depth image (eye depth in metres in r) and
            // URP's depth texture (_CameraDepthTexture), made on first use.
            public GpuTexture EnvironmentDepth, DepthTexture;
            // The camera-feed copy at each size its readers asked for (CameraFeedDemand.Scale), kept so that
            // configurations taking turns reuse theirs; Feed is this frame's.
            readonly Dictionary<(int, int), GpuTexture> _feeds = new Dictionary<(int, int), GpuTexture>();

            public GpuTexture FeedOf(GpuContext gpu, Dictionary<GpuTexture, SamplerDesc> samplers, Vector2Int size)
            {
                if (!_feeds.TryGetValue((size.x, size.y), out GpuTexture feed))
                {
                    feed = gpu.CreateTexture(size.x, size.y, TextureFormat.Rgba8Srgb);
                    samplers[feed] = SamplerDesc.LinearClamp;
                    _feeds[(size.x, size.y)] = feed;
                }
                return Feed = feed;
            }

            public void SizeReflection(GpuContext gpu, int width, int height, TextureFormat format)
            {
                if (Reflection.Width == width && Reflection.Height == height && Reflection.Format == format) return;
                Reflection.Dispose();
                ReflectionDepth.Dispose();
                Reflection = gpu.CreateTexture(width, height, format);
                ReflectionDepth = gpu.CreateTexture(width, height, DepthFormat);
            }

            public void Dispose()
            {
                foreach (var t in new[] { WorldColor, WorldDepth, CameraImage, Reflection, ReflectionDepth, Color, Depth, Opaque, Output, CausticsLayer, EnvironmentDepth, DepthTexture }) t?.Dispose();
                foreach (var feed in _feeds.Values) feed.Dispose();
            }
        }

        readonly GpuContext _gpu;
        readonly bool _ownsGpu;
        readonly ShaderPass _waterPass, _causticsPass, _backgroundPlanePass, _worldPass, _litPass, _screenBackgroundPass, _screenBackgroundDepthPass, _sensorPass;
        readonly Dictionary<string, PipelineEntry> _pipelines = new Dictionary<string, PipelineEntry>(StringComparer.Ordinal);
        readonly Dictionary<MeshData, GpuMesh> _meshes = new Dictionary<MeshData, GpuMesh>();
        readonly Dictionary<(TexturePixels, int), GpuTexture> _textures = new Dictionary<(TexturePixels, int), GpuTexture>();
        readonly Dictionary<GpuTexture, SamplerDesc> _samplers = new Dictionary<GpuTexture, SamplerDesc>();
        readonly Dictionary<string, GpuTexture> _defaultTextures = new Dictionary<string, GpuTexture>(StringComparer.Ordinal);
        readonly TexturePixels _flowMap, _normalMap, _sunMap;
        readonly SamplerDesc _flowSampler, _normalSampler, _sunSampler;
        readonly MeshData _waterMesh, _causticsMesh, _backgroundPlaneMesh;
        readonly Dictionary<Renderable, Dictionary<string, GpuTexture>> _itemTextures = new Dictionary<Renderable, Dictionary<string, GpuTexture>>();
        Targets _targets;
        // Runs WaterRipples' command buffers on this device while a frame with ripples plays (FrameSettings.Ripples).
        LavapipeBlits _blits;

        // The emulated engine's command buffers on this renderer's device (WaterRipples' passes), made on first use.
        public LavapipeBlits Blits => _blits ??= LavapipeBlits.Create(_gpu);

        public PreviewScene Scene { get; }

        // Compiles nothing yet (pipelines are built on first use, cached per keyword set and target).
        public PreviewRenderer(GpuContext gpu = null)
        {
            _ownsGpu = gpu == null;
            _gpu = gpu ?? GpuContext.Create();
            try
            {
                _waterPass = ShaderPass.Load("Water", "ARWaterForward");
                _causticsPass = ShaderPass.Load("Caustics", "ARWaterCaustics");
                _backgroundPlanePass = ShaderPass.Load("BackgroundPlane", "ARWaterBackgroundPlane");
                _worldPass = ShaderPass.Load(Path.Combine(ShaderFolder, "PreviewWorld.shader"));
                _litPass = ShaderPass.Load(Path.Combine(ShaderFolder, "PreviewLit.shader"));
                _screenBackgroundPass = ShaderPass.Load(Path.Combine(ShaderFolder, "PreviewScreen.shader"), "Background");
                _screenBackgroundDepthPass = ShaderPass.Load(Path.Combine(ShaderFolder, "PreviewScreen.shader"), "BackgroundDepth");
                _sensorPass = ShaderPass.Load(Path.Combine(ShaderFolder, "PreviewScreen.shader"), "Sensor");

                (_flowMap, _flowSampler) = PackageTexture("FlowMap.png");
                (_normalMap, _normalSampler) = PackageTexture("WaterWaves.png");
                (_sunMap, _sunSampler) = PackageTexture("CausticsSun.png");

                Scene = PreviewScene.CreateDefault(_worldPass, _litPass);
                _waterMesh = Shapes.HorizontalQuad(Scene.WaterSize);
                _causticsMesh = Shapes.HorizontalQuad(Scene.WaterSize);
                _backgroundPlaneMesh = Shapes.VerticalQuad(Vector2.one);
                // Uploads cannot happen while a command list is open: everything static goes up now.
                foreach (var item in Scene.RealWorld.Concat(Scene.Virtual))
                {
                    Mesh(item.Mesh);
                    _itemTextures[item] = TexturesOf(item);
                }
                foreach (var mesh in new[] { _waterMesh, _causticsMesh, _backgroundPlaneMesh }) Mesh(mesh);
                foreach (string name in new[] { "white", "black", "grey", "bump" }) DefaultTexture(name);
            }
            catch
            {
                if (_ownsGpu) _gpu.Dispose();
                throw;
            }
        }

        public GpuContext Gpu => _gpu;

        // The package's Textures/*.png as Unity imports them: rows flipped (PNG row 0 is v = 1), colour space and
        // wrap mode from the .meta (sRGBTexture, wrapU), bilinear.
        static (TexturePixels, SamplerDesc) PackageTexture(string file)
        {
            string path = Path.Combine(RepoPaths.Root, "Textures", file);
            if (!File.Exists(path)) throw new FileNotFoundException($"the package texture {path} is missing (Tools~/tool textures writes it)", path);
            string meta = File.Exists(path + ".meta") ? File.ReadAllText(path + ".meta") : "";
            bool srgb = !meta.Contains("sRGBTexture: 0");
            var wrap = meta.Contains("wrapU: 1") ? TextureWrap.Clamp : TextureWrap.Repeat;
            return (TexturePixels.FromImage(Png.Read(path), srgb), new SamplerDesc(TextureFilter.Linear, wrap));
        }

        // The phone camera of a pose at the frame's size: position, rotation and the AR-like off-centre projection.
        public static UnityCamera PhoneCamera(CameraPose pose, int width, int height)
        {
            var projection = UnityCamera.ArProjection(pose.VerticalFov, (float)width / height, pose.PrincipalOffset, pose.Near, pose.Far);
            return new UnityCamera(pose.Position, pose.Rotation, projection, pose.Near, pose.Far, width, height);
        }

        // A still: the package's prefab played for this one frame (PackageFrame.Play), then drawn.
        public FrameResult Render(FrameSettings settings)
        {
            if (settings == null) throw new ArgumentNullException(nameof(settings));
            settings.Validate();
            var camera = PhoneCamera(settings.Pose, settings.Width, settings.Height);
            // The package's components decide the frame (materials, keywords, the mirror, the background plane).
            Vector3 boatPlacement = settings.Ripples != null ? Scene.Boats.Single(b => b.Group == settings.Ripples.Boat).Position : default;
            var package = PackageFrame.Play(settings, camera, Scene.WaterCentre, Scene.WaterSize,
                settings.EnvironmentDepth == EnvironmentDepthLevel.DepthTexture || RefractionDepth(settings), _waterPass, _causticsPass, settings.Ripples != null ? Blits : null, boatPlacement);
            return Render(settings, camera, package, null);
        }

        // One frame as the components decided it (package, captured from a live session) for this phone camera.
        // virtualToWorld: where the preview's virtual objects go (preview --play carries them with the placed water);
        // null: where the scene has them.
        public FrameResult Render(FrameSettings settings, UnityCamera camera, PackageFrame package, Matrix4x4? virtualToWorld)
        {
            if (settings == null) throw new ArgumentNullException(nameof(settings));
            if (package == null) throw new ArgumentNullException(nameof(package));
            settings.Validate();
            var timings = new List<PassTiming>();
            var result = new FrameResult { Timings = timings };
            int w = settings.Width, h = settings.Height;
            if (camera.PixelWidth != w || camera.PixelHeight != h) throw new ArgumentException($"the camera is {camera.PixelWidth}x{camera.PixelHeight}, the frame {w}x{h}");
            EnsureTargets(settings);

            var projection = camera.Projection;
            result.Camera = camera;
            result.PackageLog = package.Log;
            _waterCentre = package.WaterToWorld.GetColumn(3);
            _waterWorldSize = package.WaterWorldSize;
            // The preview's quads are Scene.WaterSize: scaled to the components' sizes, where the components put them.
            var waterTransform = package.WaterToWorld * Matrix4x4.Scale(new Vector3(package.WaterSize.x / Scene.WaterSize.x, 1f, package.WaterSize.y / Scene.WaterSize.y));
            var causticsTransform = package.CausticsTransform * Matrix4x4.Scale(new Vector3(package.CausticsSize.x / Scene.WaterSize.x, 1f, package.CausticsSize.y / Scene.WaterSize.y));
            // Where the virtual objects are: the ripples' boat where its RippleSource was at the frame's time, all of them
            // carried with the placed water in --play.
            Matrix4x4 Placed(Renderable item)
            {
                Matrix4x4 local = settings.Ripples != null && item.Group == settings.Ripples.Boat
                    ? Matrix4x4.Translate(package.BoatOffset) * item.ObjectToWorld : item.ObjectToWorld;
                return virtualToWorld is Matrix4x4 m ? m * local : local;
            }
            var backgroundQuad = new BackgroundQuad(package.BackgroundPose, package.BackgroundSize);
            var globals = Globals(package);
            foreach (var g in package.DepthImageGlobals) globals[g.Key] = g.Value;
            var globalTextures = new Dictionary<string, GpuTexture>(StringComparer.Ordinal) { ["_ARWaterEnvironmentDepthTex"] = DefaultTexture("black") };

            // 0. The simulated phone camera (not Unity): the room, supersampled, through the "sensor".
            Timed(timings, "camera image (simulated phone camera)", cmd =>
            {
                int ss = _targets.Supersampling;
                var worldCamera = new UnityCamera(camera.Position, camera.Rotation, projection, camera.Near, camera.Far, w * ss, h * ss);
                BeginCameraPass(cmd, _targets.WorldColor, _targets.WorldDepth, new NVector4(0.02f, 0.02f, 0.02f, 1f), 0f);
                foreach (var item in Scene.RealWorld) Draw(cmd, item.Material, Mesh(item.Mesh), item.ObjectToWorld, worldCamera, globals, globalTextures, _itemTextures[item]);
                cmd.EndRenderPass();
                var sensor = new Material(_sensorPass).Set("_Noise", settings.SensorNoise).Set("_Seed", (float)(Math.Abs(settings.Time * 30.0) % 1000.0));
                sensor.SetTexture("_MainTex", _targets.WorldColor);
                BeginCameraPass(cmd, _targets.CameraImage, null, NVector4.Zero, null);
                DrawFullScreen(cmd, sensor, camera, globals, globalTextures);
                cmd.EndRenderPass();
            });

            // 0b. The depth tier: the phone's depth image of the room (ARCore's, from the simulated camera's depth), which
            // AR Foundation gives the camera background's material.
            var depthLevel = settings.EnvironmentDepth;
            if (depthLevel != EnvironmentDepthLevel.None)
            {
                var sw0 = Stopwatch.StartNew();
                _targets.EnvironmentDepth ??= _gpu.CreateTexture(w, h, TextureFormat.Rgba16Float);
                _samplers[_targets.EnvironmentDepth] = SamplerDesc.PointClamp;
                var metres = EyeDepthMillimetres(projection);
                var texels = new float[w * h * 4];
                // Render-texture rows: v = 0 (row 0) is the bottom of the view.
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++)
                    {
                        int t = ((h - 1 - y) * w + x) * 4;
                        bool hole = x < settings.DepthHoleFraction * w;
                        float holeDepth = settings.Fault == PlantedFault.DepthHoleAsFarDistance ? settings.Pose.Far * 0.99f : 0f;
                        texels[t] = hole ? holeDepth : metres[y * w + x] / 1000f;
                        texels[t + 3] = 1f;
                    }
                _targets.EnvironmentDepth.Upload(texels);
                // ARWaterDepth's EnvironmentDepthImage: the same image for the water (withdrawn: black, unread).
                if (package.DepthImagePublished) globalTextures["_ARWaterEnvironmentDepthTex"] = _targets.EnvironmentDepth;
                timings.Add(new PassTiming("camera image (simulated phone depth)", sw0.Elapsed.TotalMilliseconds));
            }

            // PlanarReflection's decision for this camera, made before the copy here (in Unity the copy of the next frame
            // follows this frame's readers, CameraFeedDemand).
            bool planar = settings.Effects.Water && settings.Effects.Reflection == ReflectionMode.Planar;
            UnityCamera mirror = null;
            string reflectionNote = null;
            bool reflects = planar && ReflectionCamera(settings, camera, package, out mirror, out reflectionNote);

            // 1. ARCameraFeed: the reduced, screen-aligned copy, published as _ARWaterCameraFeedTex, when something reads
            // it: the background plane of a rendered reflection, the analytic tier, refraction without the opaque texture.
            result.FeedReaders = settings.Effects.Water ? package.FeedReaders : CameraFeedReaders.None;
            // At the size its readers need, as ARCameraFeed sizes its copy.
            result.FeedScale = CameraFeedDemand.Scale(settings.CameraFeedScale, result.FeedReaders, package.ReflectionScale);
            _targets.FeedOf(_gpu, _samplers, ReflectionTextureSize.Compute(w, h, result.FeedScale));
            if (result.FeedReaders != CameraFeedReaders.None)
                Timed(timings, "camera feed copy (ARCameraFeed)", cmd => cmd.Blit(_targets.CameraImage, _targets.Feed, linear: true));
            globalTextures["_ARWaterCameraFeedTex"] = _targets.Feed;

            var water = WaterMaterial(settings, package);
            // The planted fault renders the whole texture from the main camera's view.
            if (settings.Fault == PlantedFault.ReflectionNotMirrored) water.Set("_ReflectionUVTransform", 1f, 1f, 0f, 0f);
            // WaterRipples' state as its shader left it on this device (the material's _RIPPLES came from the component).
            if (package.RippleTexture != null)
            {
                water.SetTexture("_RippleTex", Blits.Image(package.RippleTexture));
                // The frame's own simulation passes (the history before it is not this frame's work).
                timings.Add(new PassTiming("ripple simulation (WaterRipples)", package.RippleMilliseconds));
                result.RippleCells = (long)package.RippleTexture.width * package.RippleTexture.height;
                result.RippleStepPasses = package.RippleStepPasses;
                result.RippleSourcePasses = package.RippleSourcePasses;
            }
            // The water's part of this camera's view, which is all of the reflection texture the water samples
            // (ScreenBounds; the bench compares it with what the reflection pass draws).
            {
                float hx = Scene.WaterSize.x * 0.5f, hz = Scene.WaterSize.y * 0.5f;
                result.WaterInView = ScreenBounds.TryCompute(camera.Projection * camera.WorldToCamera,
                    waterTransform.MultiplyPoint(new Vector3(-hx, 0f, -hz)), waterTransform.MultiplyPoint(new Vector3(-hx, 0f, hz)),
                    waterTransform.MultiplyPoint(new Vector3(hx, 0f, hz)), waterTransform.MultiplyPoint(new Vector3(hx, 0f, -hz)),
                    water.GetFloat("_ReflectionDistortion"), out result.WaterViewport);
            }
            var caustics = package.Caustics != null ? Material.FromEngine(package.Caustics, _causticsPass) : new Material(_causticsPass);
            result.NormalMapMipLevel = ChooseMipLevels(camera, water, caustics);

            // 2. PlanarReflection for this camera.
            water.SetTexture("_ReflectionTex", DefaultTexture("black"));
            if (planar)
            {
                if (reflects)
                {
                    // The texture PlanarReflection rendered into: the part of the full one the water reads.
                    _samplers.Remove(_targets.Reflection);
                    _targets.SizeReflection(_gpu, mirror.PixelWidth, mirror.PixelHeight, ReflectionTargetFormat(package.ReflectionFormat));
                    _samplers[_targets.Reflection] = SamplerDesc.LinearClamp;
                    Timed(timings, "planar reflection (mirrored camera)", cmd =>
                    {
                        BeginCameraPass(cmd, _targets.Reflection, _targets.ReflectionDepth,
                            settings.Fault == PlantedFault.ReflectionAlphaIgnored ? new NVector4(0f, 0f, 0f, 1f) : NVector4.Zero, 0f);
                        if (settings.Effects.VirtualObjects)
                            foreach (var item in Scene.Virtual.Where(i => Visible(settings, i))) Draw(cmd, item.Material, Mesh(item.Mesh), Placed(item), mirror, globals, globalTextures, null);
                        var plane = new Material(_backgroundPlanePass);
                        var quad = Matrix4x4.TRS(backgroundQuad.Pose.position, backgroundQuad.Pose.rotation, new Vector3(backgroundQuad.Size.x, backgroundQuad.Size.y, 1f));
                        Draw(cmd, plane, Mesh(_backgroundPlaneMesh), quad, mirror, globals, globalTextures, null);
                        cmd.EndRenderPass();
                    });
                    water.SetTexture("_ReflectionTex", _targets.Reflection);
                    result.ReflectionRendered = true;
                    result.ReflectionTextureFormat = _targets.Reflection.Format;
                    // Where that texture lies in the view, from the remap the water got (ReflectionViewport.UVTransform:
                    // uv' = uv * xy + zw maps the viewport onto [0,1]).
                    float[] uv = water.Get("_ReflectionUVTransform");
                    result.ReflectionUVTransform = new Vector4(uv[0], uv[1], uv[2], uv[3]);
                    result.ReflectionViewport = new Rect(-uv[2] / uv[0], -uv[3] / uv[1], 1f / uv[0], 1f / uv[1]);
                    result.ReflectionFullSize = package.ReflectionFullSize;
                }
                else
                {
                    result.ReflectionNote = reflectionNote;
                }
            }

            // 3. The main camera (URP forward renderer).
            Timed(timings, "background + opaques + caustics", cmd =>
            {
                BeginCameraPass(cmd, _targets.Color, _targets.Depth, NVector4.Zero, 0f);
                // With occlusion (an AROcclusionManager) AR Foundation's background writes the real world's depth too.
                var background = new Material(depthLevel != EnvironmentDepthLevel.None ? _screenBackgroundDepthPass : _screenBackgroundPass);
                background.SetTexture("_MainTex", _targets.CameraImage);
                if (depthLevel != EnvironmentDepthLevel.None) background.SetTexture("_EnvironmentDepth", _targets.EnvironmentDepth);
                DrawFullScreen(cmd, background, camera, globals, globalTextures);
                // The opaques in queue order, the caustics plane at its material's queue among them (after the virtual
                // opaques of its own queue; CausticsPlane moves it before them with depth).
                var opaques = settings.Effects.VirtualObjects ? Scene.Virtual.Where(i => Visible(settings, i)).OrderBy(i => i.Material.Queue).ToList() : new List<Renderable>();
                int causticsQueue = settings.Fault == PlantedFault.CausticsAfterOpaques ? int.MaxValue : caustics.Queue;
                foreach (var item in opaques.Where(i => i.Material.Queue <= causticsQueue)) Draw(cmd, item.Material, Mesh(item.Mesh), Placed(item), camera, globals, globalTextures, null);
                if (package.CausticsPlaneDrawn)
                    Draw(cmd, caustics, Mesh(_causticsMesh), causticsTransform, camera, globals, globalTextures, null,
                        settings.Fault == PlantedFault.CausticsOpaque ? BlendMode.Opaque : (BlendMode?)null);
                foreach (var item in opaques.Where(i => i.Material.Queue > causticsQueue)) Draw(cmd, item.Material, Mesh(item.Mesh), Placed(item), camera, globals, globalTextures, null);
                cmd.EndRenderPass();
            });
            if (depthLevel == EnvironmentDepthLevel.DepthTexture || RefractionDepth(settings))
            {
                // URP's Depth Texture Mode After Opaques: the depth attachment (the virtual opaques, and the real world
                // where the background writes it) copied.
                _targets.DepthTexture ??= _gpu.CreateTexture(w, h, DepthFormat);
                _samplers[_targets.DepthTexture] = SamplerDesc.PointClamp;
                Timed(timings, "depth texture copy", cmd => cmd.Copy(_targets.Depth, _targets.DepthTexture));
                result.DepthTextureCopied = true;
                globalTextures["_CameraDepthTexture"] = _targets.DepthTexture;
            }
            if (settings.OpaqueTexture)
            {
                Timed(timings, "opaque texture copy", cmd => cmd.Blit(_targets.Color, _targets.Opaque, linear: true));
                globalTextures["_CameraOpaqueTexture"] = _targets.Opaque;
            }
            if (settings.Effects.Water)
            {
                Timed(timings, "water (transparent)", cmd =>
                {
                    BeginCameraPass(cmd, _targets.Color, _targets.Depth, null, null);
                    var transform = waterTransform;
                    if (settings.Fault == PlantedFault.WaterOversized) transform *= Matrix4x4.Scale(new Vector3(1.25f, 1f, 1.25f));
                    Draw(cmd, water, Mesh(_waterMesh), transform, camera, globals, globalTextures, null);
                    cmd.EndRenderPass();
                });
            }
            Timed(timings, "final blit", cmd => cmd.Blit(_targets.Color, _targets.Output, linear: false, flipY: true));

            // Not part of the frame: the caustics plane's fragments alone, unblended, for checks of the light they add.
            if ((settings.Capture & Captures.CausticsLayer) != 0)
            {
                _targets.CausticsLayer ??= _gpu.CreateTexture(w, h, ColorFormat);
                Timed(timings, "caustics layer (capture)", cmd =>
                {
                    BeginCameraPass(cmd, _targets.CausticsLayer, null, NVector4.Zero, null);
                    Draw(cmd, caustics, Mesh(_causticsMesh), causticsTransform, camera, globals, globalTextures, null, BlendMode.Opaque);
                    cmd.EndRenderPass();
                });
                var floats = _targets.CausticsLayer.ReadFloats();
                result.CausticsLayer = new float[floats.Length];
                for (int y = 0; y < h; y++) Array.Copy(floats, (h - 1 - y) * w * 4, result.CausticsLayer, y * w * 4, w * 4);
            }

            var sw = Stopwatch.StartNew();
            if ((settings.Capture & Captures.Depth) != 0) result.Depth = ReadDepthImage(projection);
            result.Frame = ReadSrgbImage(_targets.Output, false);
            if ((settings.Capture & Captures.CameraImage) != 0) result.CameraImage = ReadSrgbImage(_targets.CameraImage, true);
            if ((settings.Capture & Captures.CameraFeed) != 0) result.CameraFeed = ReadSrgbImage(_targets.Feed, true);
            if ((settings.Capture & Captures.Reflection) != 0)
            {
                result.ReflectionTexture = ReadLinearImage(_targets.Reflection);
                result.Reflection = result.ReflectionRendered ? InFullTexture(result.ReflectionTexture, result.ReflectionUVTransform, result.ReflectionFullSize)
                    : result.ReflectionTexture;
            }
            if ((settings.Capture & Captures.OpaqueTexture) != 0 && settings.OpaqueTexture) result.OpaqueTexture = ReadLinearImage(_targets.Opaque);
            timings.Add(new PassTiming("readback", sw.Elapsed.TotalMilliseconds));

            // Not part of the frame, and after every readback (it writes the depth buffer): the fragments each surface
            // shades. Caustics first: the water, 5 mm above them, would hide them.
            if ((settings.Capture & Captures.Coverage) != 0)
            {
                // Where the depth buffer holds the real world, both test their depth pulled towards the camera by
                // _DepthTestBias (ARWaterDepthTestPosition): the same scaling about the camera here.
                float bias = water.GetFloat("_DepthTestBias");
                var pulled = Matrix4x4.Translate(camera.Position) * Matrix4x4.Scale(Vector3.one * (1f - bias)) * Matrix4x4.Translate(-camera.Position);
                // The plane draws only with Caustics Target Plane (CausticsPlane disables its renderer otherwise).
                if (settings.Effects.Caustics && settings.Effects.CausticsTarget == CausticsTarget.Plane) result.CausticsFragments = Coverage(timings, _causticsMesh, pulled * causticsTransform, camera, globals, globalTextures);
                if (settings.Effects.Water) result.WaterFragments = Coverage(timings, _waterMesh, pulled * waterTransform, camera, globals, globalTextures);
            }
            return result;
        }

        // Pixels a mesh covers in front of the frame's depth: drawn with the background plane's shader (alpha 1, no culling,
        // the pass's depth test) into a target cleared to alpha 0, read back and counted. Coverage, not invocations: a
        // tile-based GPU with early depth shades about that many fragments for a single quad.
        long Coverage(List<PassTiming> timings, MeshData mesh, Matrix4x4 transform, UnityCamera camera,
            Dictionary<string, float[]> globals, Dictionary<string, GpuTexture> globalTextures)
        {
            _targets.CausticsLayer ??= _gpu.CreateTexture(camera.PixelWidth, camera.PixelHeight, ColorFormat);
            Timed(timings, "coverage (capture)", cmd =>
            {
                BeginCameraPass(cmd, _targets.CausticsLayer, _targets.Depth, NVector4.Zero, null);
                Draw(cmd, new Material(_backgroundPlanePass), Mesh(mesh), transform, camera, globals, globalTextures, null);
                cmd.EndRenderPass();
            });
            var floats = _targets.CausticsLayer.ReadFloats();
            long n = 0;
            for (int i = 3; i < floats.Length; i += 4)
                if (floats[i] > 0.5f) n++;
            return n;
        }

        static bool Visible(FrameSettings s, Renderable item) => s.Effects.OnlyGroups == null || s.Effects.OnlyGroups.Contains(item.Group);

        // ---- the package's components, as the preview emulates them ----

        // WaterSurface's runtime material as the AR camera rendered with it, and the preview's planted faults over it.
        Material WaterMaterial(FrameSettings s, PackageFrame package)
        {
            if (package.Water == null)
            {
                if (s.Effects.Water) throw new InvalidOperationException("the water has no runtime material: " + string.Join("; ", package.Log));
                // Not drawn (not placed yet): the shader's defaults serve the view's bounds and mip levels.
                return new Material(_waterPass);
            }
            var m = Material.FromEngine(package.Water, _waterPass);
            if (s.Fault == PlantedFault.RefractionLeaks) m.DisableKeyword("_REFRACTION_DEPTH");
            if (s.Fault == PlantedFault.HardOutline) m.Set("_OutlineFade", 0f);
            if (s.Fault == PlantedFault.SinglePrecisionClock)
            {
                var phase = SinglePrecisionFlowPhase((float)s.Time, m.GetFloat("_FlowSpeed"), new Vector2(m.GetFloat("_JumpU"), m.GetFloat("_JumpV")));
                m.Set("_FlowPhase", phase.x, phase.y, phase.z, phase.w);
            }
            if (s.Fault == PlantedFault.FrozenJump)
            {
                var phase = m.Get("_FlowPhase");
                m.Set("_FlowPhase", phase[0], 0f, 0f, phase[3]);
            }
            return m;
        }

        // The reflection target in the format PlanarReflection chose (ReflectionTextureRules.ChooseFormat): 8-bit RGBA
        // by default; its HDR choice B10G11R11 stood in for by RGBA16F, which lavapipe can also blit.
        public static TextureFormat ReflectionTargetFormat(UnityEngine.Experimental.Rendering.GraphicsFormat format) => format switch
        {
            UnityEngine.Experimental.Rendering.GraphicsFormat.R8G8B8A8_SRGB => TextureFormat.Rgba8Srgb,
            UnityEngine.Experimental.Rendering.GraphicsFormat.R8G8B8A8_UNorm => TextureFormat.Rgba8Unorm,
            UnityEngine.Experimental.Rendering.GraphicsFormat.B10G11R11_UFloatPack32 => TextureFormat.Rgba16Float,
            _ => throw new ArgumentOutOfRangeException(nameof(format), format, "not a format PlanarReflection chooses"),
        };

        static bool RefractionDepth(FrameSettings s) => s.Effects.Water && s.Effects.Refraction && s.OpaqueTexture && s.DepthTexture;

        // The mistake WaterClock avoids: the same formula in float, which loses the phase after hours.
        static Vector4 SinglePrecisionFlowPhase(float time, float speed, Vector2 jump)
        {
            float t = time * speed, whole = Mathf.Floor(t);
            float Frac(float v) => v - Mathf.Floor(v);
            return new Vector4(t - whole, Frac(whole * jump.x), Frac(whole * jump.y), 0f);
        }

        // The mirrored camera PlanarReflection rendered with (its view, oblique projection, texture size); the planted
        // fault renders the reflection from the main camera's own view instead.
        static bool ReflectionCamera(FrameSettings s, UnityCamera camera, PackageFrame package, out UnityCamera mirror, out string note)
        {
            mirror = null;
            if (s.Fault == PlantedFault.ReflectionNotMirrored)
            {
                var plain = ReflectionTextureSize.Compute(camera.PixelWidth, camera.PixelHeight, s.ReflectionScale);
                mirror = new UnityCamera(camera.WorldToCamera, camera.Projection, camera.Position, camera.Near, camera.Far, plain.x, plain.y, invertCulling: false);
                note = "planted fault: not mirrored";
                return true;
            }
            PackageFrame.RenderedCamera m = package.Mirror;
            if (m == null)
            {
                note = "PlanarReflection: " + package.Reflection + " (the reflection is black)";
                return false;
            }
            mirror = new UnityCamera(m.WorldToCamera, m.Projection, m.Position, camera.Near, camera.Far, m.Width, m.Height, m.InvertCulling);
            note = null;
            return true;
        }

        // The background plane as BackgroundPlane placed and sized it for the reflection camera.
        readonly record struct BackgroundQuad(Pose Pose, Vector2 Size);

        Dictionary<string, float[]> Globals(PackageFrame package)
        {
            var light = Scene.Light;
            return new Dictionary<string, float[]>(StringComparer.Ordinal)
            {
                // URP's main light (the water's glint, the caustics' tint): the scene's directional light where it has
                // one (preview --play: as ARLightEstimation set it), else the room's window light, as a scene's
                // Directional Light would be once ARLightEstimation drives it: direction towards it, linear colour
                // times intensity, the same values the simulated room and the boats are lit with.
                ["_MainLightPosition"] = V(package.MainLightDirection ?? light.DirectionToLight, 0f),
                ["_MainLightColor"] = V(package.MainLightDirection != null ? package.MainLightColor : light.Color, 1f),
                ["_PreviewLightDirection"] = V(light.DirectionToLight, 0f),
                ["_PreviewLightColor"] = V(light.Color, 1f),
                ["_PreviewAmbientSky"] = V(light.AmbientSky, 1f),
                ["_PreviewAmbientGround"] = V(light.AmbientGround, 1f),
                ["_PreviewLampPosition"] = V(light.LampPosition, 1f),
                ["_PreviewLampColor"] = V(light.LampColor, 1f),
            };
        }

        // One mip level per texture and frame, the one trilinear filtering picks at the water's centre (the
        // harness has single-level textures): box-filtered levels as Unity's importer generates them.
        int ChooseMipLevels(UnityCamera camera, Material water, Material caustics)
        {
            // Tiling and Caustics Scale are per metre: texels across the water = width * tiles per metre * metres.
            float tiling = water.GetFloat("_Tiling") * _waterWorldSize.x;
            int normalLevel = MipLevel(camera, _normalMap.Width * tiling);
            int flowLevel = MipLevel(camera, _flowMap.Width);
            foreach (var m in new[] { water, caustics })
            {
                m.SetTexture("_FlowMap", Texture(_flowMap, flowLevel, _flowSampler));
                m.SetTexture("_NormalMap", Texture(_normalMap, normalLevel, _normalSampler));
            }
            // The sun map's lookup is LOD 0 in the shader.
            caustics.SetTexture("_SunMap", Texture(_sunMap, 0, _sunSampler));
            return normalLevel;
        }

        // The water's centre and size in metres this frame, where the components have it.
        Vector3 _waterCentre;
        Vector2 _waterWorldSize;

        int MipLevel(UnityCamera camera, float texelsAcrossWater)
        {
            var centre = camera.WorldToImagePixel(_waterCentre);
            float step = 0.01f;
            var right = camera.WorldToImagePixel(_waterCentre + Vector3.right * step);
            var forward = camera.WorldToImagePixel(_waterCentre + Vector3.forward * step);
            if (centre == null || right == null || forward == null) return 0;
            float du = texelsAcrossWater / _waterWorldSize.x * step, dv = texelsAcrossWater / _waterWorldSize.y * step;
            float pixelsU = (right.Value - centre.Value).magnitude, pixelsV = (forward.Value - centre.Value).magnitude;
            float texelsPerPixel = Mathf.Max(du / Mathf.Max(pixelsU, 1e-4f), dv / Mathf.Max(pixelsV, 1e-4f));
            int level = Mathf.Max(0, Mathf.RoundToInt(Mathf.Log(Mathf.Max(texelsPerPixel, 1f), 2f)));
            return Math.Min(level, 8);
        }

        // ---- drawing ----

        void Timed(List<PassTiming> timings, string pass, Action<CommandList> record)
        {
            var sw = Stopwatch.StartNew();
            using (var cmd = _gpu.BeginCommands())
            {
                record(cmd);
                cmd.Submit();
            }
            timings.Add(new PassTiming(pass, sw.Elapsed.TotalMilliseconds));
        }

        // A camera pass into a render texture with Unity's layout (v = 0 at the bottom of the view): the flipped
        // GPU projection plus a negative-height viewport (see UnityCamera).
        void BeginCameraPass(CommandList cmd, GpuTexture color, GpuTexture depth, NVector4? clearColor, float? clearDepth)
        {
            cmd.BeginRenderPass(color, depth, clearColor, clearDepth);
            _passColor = color?.Format;
            _passDepth = depth?.Format;
            var size = color ?? depth;
            cmd.SetViewport(0f, size.Height, size.Width, -size.Height);
        }

        void Draw(CommandList cmd, Material material, GpuMesh mesh, Matrix4x4 objectToWorld, UnityCamera camera,
            Dictionary<string, float[]> globals, Dictionary<string, GpuTexture> globalTextures, Dictionary<string, GpuTexture> objectTextures,
            BlendMode? blendOverride = null)
        {
            var entry = Pipeline(material, _passColor, _passDepth, camera.InvertCulling, blendOverride);
            var perDraw = new Dictionary<string, float[]>(StringComparer.Ordinal)
            {
                ["unity_ObjectToWorld"] = M(objectToWorld),
                ["unity_WorldToObject"] = M(objectToWorld.inverse),
                ["unity_WorldTransformParams"] = new[] { 0f, 0f, 0f, Matrix4x4.Determinant(objectToWorld) < 0f ? -1f : 1f },
            };
            if (objectTextures != null)
                foreach (var kv in objectTextures) material.SetTexture(kv.Key, kv.Value);
            cmd.Draw(entry.Pipeline, mesh, Resources(entry, material, perDraw, camera, globals, globalTextures));
        }

        void DrawFullScreen(CommandList cmd, Material material, UnityCamera camera, Dictionary<string, float[]> globals, Dictionary<string, GpuTexture> globalTextures)
        {
            var entry = Pipeline(material, _passColor, _passDepth, camera.InvertCulling, null);
            cmd.Draw(entry.Pipeline, 3, Resources(entry, material, new Dictionary<string, float[]>(), camera, globals, globalTextures));
        }

        // The formats of the pass being recorded: pipelines are made per format pair.
        TextureFormat? _passColor, _passDepth;

        ResourceSet Resources(PipelineEntry entry, Material material, Dictionary<string, float[]> perDraw, UnityCamera camera,
            Dictionary<string, float[]> globals, Dictionary<string, GpuTexture> globalTextures)
        {
            var perCamera = new Dictionary<string, float[]>(StringComparer.Ordinal)
            {
                ["unity_MatrixV"] = M(camera.WorldToCamera),
                ["unity_MatrixVP"] = M(camera.ViewProjection),
                ["_ProjectionParams"] = V(camera.ProjectionParams),
                ["_ZBufferParams"] = V(camera.ZBufferParams),
                ["_ScreenParams"] = V(camera.ScreenParams),
                ["_Time"] = V(UnityCamera.TimeParams(_time)),
                ["_WorldSpaceCameraPos"] = V(camera.Position, 0f),
            };
            var set = new ResourceSet();
            foreach (var slot in entry.Pipeline.Bindings.Slots)
            {
                switch (slot.Kind)
                {
                    case BindingKind.UniformBuffer:
                        var data = slot.Block.CreateData();
                        foreach (var member in slot.Block.Members)
                        {
                            float[] value = perDraw.TryGetValue(member.Name, out var v) ? v
                                : material.TryGetUniform(member.Name, out var mv) ? mv
                                : perCamera.TryGetValue(member.Name, out var cv) ? cv
                                : globals.TryGetValue(member.Name, out var gv) ? gv
                                : throw new InvalidOperationException($"{material.Pass.Label}: nothing sets {slot.Block.Name}.{member.Name} (not a material property, per-draw, per-camera or global value)");
                            data.Set(member.Name, value.Take(member.Size / 4).ToArray());
                        }
                        set.Uniform(slot.Binding, data);
                        break;
                    case BindingKind.Texture:
                        set.Texture(slot.Binding, ResolveTexture(material, slot.Name, globalTextures));
                        break;
                    case BindingKind.Sampler:
                        // Core RP's GlobalSamplers.hlsl: samplers of their own, not of a texture.
                        if (slot.Name == "sampler_PointClamp")
                        {
                            set.Sampler(slot.Binding, SamplerDesc.PointClamp);
                            break;
                        }
                        string textureName = slot.Name.StartsWith("sampler", StringComparison.Ordinal) ? slot.Name.Substring("sampler".Length) : slot.Name;
                        var texture = ResolveTexture(material, textureName, globalTextures);
                        set.Sampler(slot.Binding, _samplers.TryGetValue(texture, out var desc) ? desc : SamplerDesc.LinearClamp);
                        break;
                    default:
                        throw new NotSupportedException($"{material.Pass.Label}: binding {slot.Binding} ({slot.Kind} {slot.Name}) is not something a material binds");
                }
            }
            return set;
        }

        GpuTexture ResolveTexture(Material material, string name, Dictionary<string, GpuTexture> globalTextures)
        {
            var t = material.GetTexture(name);
            if (t != null) return t;
            if (globalTextures.TryGetValue(name, out t)) return t;
            string fallback = material.TextureDefault(name);
            if (fallback != null) return DefaultTexture(fallback.Length == 0 ? "grey" : fallback);
            // A global nobody set: Unity binds its default (grey) texture, which is what a missing feed looks like.
            if (name.StartsWith("_ARWater", StringComparison.Ordinal) || name == "_CameraOpaqueTexture") return DefaultTexture("grey");
            throw new InvalidOperationException($"{material.Pass.Label}: no texture for {name}");
        }

        GpuTexture DefaultTexture(string name)
        {
            if (_defaultTextures.TryGetValue(name, out var t)) return t;
            float[] c = name switch
            {
                "white" => new[] { 1f, 1f, 1f, 1f },
                "black" => new[] { 0f, 0f, 0f, 0f },
                "grey" or "gray" => new[] { 0.5f, 0.5f, 0.5f, 0.5f },
                "linearGrey" => new[] { 0.5f, 0.5f, 0.5f, 0.5f },
                "bump" => new[] { 0.5f, 0.5f, 1f, 0.5f },
                "red" => new[] { 1f, 0f, 0f, 1f },
                _ => throw new ArgumentException($"unknown default texture \"{name}\""),
            };
            t = _gpu.CreateTexture(1, 1, TextureFormat.Rgba8Unorm);
            t.Upload(c);
            _samplers[t] = SamplerDesc.PointRepeat;
            return _defaultTextures[name] = t;
        }

        double _time;

        PipelineEntry Pipeline(Material material, TextureFormat? color, TextureFormat? depth, bool invertCulling, BlendMode? blendOverride)
        {
            var keywords = material.Keywords();
            string key = $"{material.Pass.Shader.Path}|{material.Pass.Pass.Name}|{string.Join("+", keywords)}|{color}|{depth}|{invertCulling}|{blendOverride}";
            if (_pipelines.TryGetValue(key, out var entry)) return entry;
            var variant = ShaderCompiler.Compile(ShaderVariant.Select(material.Pass.Pass, keywords));
            var desc = new GraphicsPipelineDesc
            {
                VertexSpirv = variant.Vertex.OptimizedSpirv,
                FragmentSpirv = variant.Fragment.OptimizedSpirv,
                VertexInputs = VertexInputs(variant),
                ColorFormat = color,
                DepthFormat = depth,
            };
            ApplyRenderState(material.Pass, desc, invertCulling);
            if (blendOverride is BlendMode blend) desc.Blend = blend;
            entry = new PipelineEntry { Pipeline = _gpu.CreateGraphicsPipeline(desc), Variant = variant };
            return _pipelines[key] = entry;
        }

        // The ShaderLab render state of the pass, under the preview's conventions (reversed Z, flipped viewport).
        static void ApplyRenderState(ShaderPass pass, GraphicsPipelineDesc desc, bool invertCulling)
        {
            string blend = Normalise(pass.State("Blend"));
            desc.Blend = blend switch
            {
                null or "Off" => BlendMode.Opaque,
                "SrcAlpha OneMinusSrcAlpha" => BlendMode.Alpha,
                "One OneMinusSrcAlpha" => BlendMode.Premultiplied,
                "One One" => BlendMode.Additive,
                _ => throw new NotSupportedException($"{pass.Label}: Blend {blend} is not modelled by the preview"),
            };
            string zwrite = Normalise(pass.State("ZWrite"));
            desc.DepthWrite = zwrite == null || zwrite == "On";
            string ztest = Normalise(pass.State("ZTest")) ?? "LEqual";
            desc.DepthTest = ztest != "Off";
            // Reversed Z: Unity flips every comparison (LEqual -> GreaterEqual) on Vulkan.
            desc.DepthCompare = ztest switch
            {
                "Less" => DepthCompare.Greater,
                "LEqual" => DepthCompare.GreaterEqual,
                "Equal" => DepthCompare.Equal,
                "GEqual" => DepthCompare.LessEqual,
                "Greater" => DepthCompare.Less,
                "Always" or "Off" => DepthCompare.Always,
                _ => throw new NotSupportedException($"{pass.Label}: ZTest {ztest} is not modelled by the preview"),
            };
            string cull = Normalise(pass.State("Cull")) ?? "Back";
            desc.Cull = cull switch
            {
                "Back" => CullMode.Back,
                "Front" => CullMode.Front,
                "Off" => CullMode.Off,
                _ => throw new NotSupportedException($"{pass.Label}: Cull {cull} is not modelled by the preview"),
            };
            // Unity's clockwise front faces appear counter-clockwise in the flipped framebuffer; GL.invertCulling flips back.
            desc.FlipFrontFace = !invertCulling;
        }

        static string Normalise(string state) => state == null ? null : string.Join(" ", state.Split((char[])null, StringSplitOptions.RemoveEmptyEntries));

        // Vertex inputs by location, from the names glslang gives the HLSL attributes (input.positionOS, ...).
        static VertexInput[] VertexInputs(CompiledVariant variant)
        {
            var inputs = variant.Vertex.Reflection.Inputs.OrderBy(i => i.Location).ToList();
            var result = new VertexInput[inputs.Count];
            for (int i = 0; i < inputs.Count; i++)
            {
                if (inputs[i].Location != i) throw new NotSupportedException($"{variant}: vertex inputs must use locations 0..n-1 (got {inputs[i].Name} at {inputs[i].Location})");
                string n = inputs[i].Name.ToLowerInvariant();
                result[i] = n.Contains("position") ? VertexInput.Position
                    : n.Contains("normal") ? VertexInput.Normal
                    : n.Contains("tangent") ? VertexInput.Tangent
                    : n.Contains("uv") || n.Contains("texcoord") ? VertexInput.Uv
                    : throw new NotSupportedException($"{variant}: cannot tell which mesh stream vertex input {inputs[i].Name} reads");
            }
            return result;
        }

        // ---- resources ----

        GpuMesh Mesh(MeshData data)
        {
            if (_meshes.TryGetValue(data, out var mesh)) return mesh;
            mesh = _gpu.CreateMesh(data.PositionArray(), data.IndexArray(), data.NormalArray(), data.UvArray(), data.TangentArray());
            return _meshes[data] = mesh;
        }

        GpuTexture Texture(TexturePixels pixels, int level, SamplerDesc sampler)
        {
            if (_textures.TryGetValue((pixels, level), out var t)) return t;
            var source = level == 0 ? pixels : pixels.Downsampled(level);
            t = _gpu.CreateTexture(source.Width, source.Height, source.Srgb ? TextureFormat.Rgba8Srgb : TextureFormat.Rgba8Unorm);
            t.Upload(source.Rgba);
            _samplers[t] = sampler;
            return _textures[(pixels, level)] = t;
        }

        Dictionary<string, GpuTexture> TexturesOf(Renderable item)
        {
            if (item.Textures.Count == 0) return null;
            var result = new Dictionary<string, GpuTexture>(StringComparer.Ordinal);
            foreach (var kv in item.Textures)
            {
                var wrap = kv.Key == "_OcclusionMap" ? TextureWrap.Clamp : TextureWrap.Repeat;
                result[kv.Key] = Texture(kv.Value, 0, new SamplerDesc(TextureFilter.Linear, wrap));
            }
            if (item.Textures.ContainsKey("_OcclusionMap"))
            {
                var r = Scene.FloorOcclusionRect;
                item.Material.Set("_OcclusionRect", r.x, r.y, r.z, r.w);
            }
            return result;
        }

        void EnsureTargets(FrameSettings s)
        {
            _time = s.Time;
            var reflectionSize = ReflectionTextureSize.Compute(s.Width, s.Height, s.ReflectionScale);
            if (_targets != null && _targets.Width == s.Width && _targets.Height == s.Height && _targets.Supersampling == s.CameraSupersampling
                && _targets.Opaque.Width == Math.Max(1, s.Width / s.OpaqueDownsampling) && _targets.Opaque.Height == Math.Max(1, s.Height / s.OpaqueDownsampling))
                return;
            _targets?.Dispose();
            int ss = s.CameraSupersampling;
            _targets = new Targets
            {
                Width = s.Width, Height = s.Height, Supersampling = ss,
                WorldColor = _gpu.CreateTexture(s.Width * ss, s.Height * ss, TextureFormat.Rgba16Float),
                WorldDepth = _gpu.CreateTexture(s.Width * ss, s.Height * ss, DepthFormat),
                CameraImage = _gpu.CreateTexture(s.Width, s.Height, TextureFormat.Rgba8Srgb),
                Reflection = _gpu.CreateTexture(reflectionSize.x, reflectionSize.y, ColorFormat),
                ReflectionDepth = _gpu.CreateTexture(reflectionSize.x, reflectionSize.y, DepthFormat),
                Color = _gpu.CreateTexture(s.Width, s.Height, CameraColorFormat),
                Depth = _gpu.CreateTexture(s.Width, s.Height, DepthFormat),
                Opaque = _gpu.CreateTexture(Math.Max(1, s.Width / s.OpaqueDownsampling), Math.Max(1, s.Height / s.OpaqueDownsampling), CameraColorFormat),
                Output = _gpu.CreateTexture(s.Width, s.Height, TextureFormat.Rgba8Srgb),
            };
            foreach (var t in new[] { _targets.WorldColor, _targets.CameraImage, _targets.Reflection, _targets.Color, _targets.Opaque })
                _samplers[t] = SamplerDesc.LinearClamp;
        }

        // The rendered part of the reflection placed in the full texture it is part of (transparent black elsewhere): the
        // texture as the water's screen UV reads it. Rows top first; the part's rectangle is y up.
        // The part (rows top first) where the full texture's texels read it: each texel centre through the water's
        // remap, sampled bilinearly with clamping as the water samples it; texels outside the part stay empty.
        static Image InFullTexture(Image part, Vector4 transform, Vector2Int full)
        {
            var image = new Image(full.x, full.y);
            for (int fy = 0; fy < full.y; fy++)
                for (int fx = 0; fx < full.x; fx++)
                {
                    Vector2 uv = ReflectionViewport.TextureUV(new Vector2((fx + 0.5f) / full.x, 1f - (fy + 0.5f) / full.y), transform);
                    if (!(uv.x >= 0f && uv.x <= 1f && uv.y >= 0f && uv.y <= 1f)) continue;
                    float px = uv.x * part.Width - 0.5f, py = (1f - uv.y) * part.Height - 0.5f;
                    int x0 = (int)Math.Floor(px), y0 = (int)Math.Floor(py);
                    float tx = px - x0, ty = py - y0;
                    int xa = Math.Clamp(x0, 0, part.Width - 1), xb = Math.Clamp(x0 + 1, 0, part.Width - 1);
                    int ya = Math.Clamp(y0, 0, part.Height - 1), yb = Math.Clamp(y0 + 1, 0, part.Height - 1);
                    for (int c = 0; c < 4; c++)
                    {
                        float top = part[xa, ya, c] + (part[xb, ya, c] - part[xa, ya, c]) * tx;
                        float bottom = part[xa, yb, c] + (part[xb, yb, c] - part[xa, yb, c]) * tx;
                        image[fx, fy, c] = top + (bottom - top) * ty;
                    }
                }
            return image;
        }

        // An sRGB texture as displayed: bytes / 255, rows top first (flip: render textures have v = 0 at the bottom).
        static Image ReadSrgbImage(GpuTexture texture, bool flip)
        {
            var bytes = texture.ReadBytes();
            var image = new Image(texture.Width, texture.Height);
            for (int y = 0; y < texture.Height; y++)
            {
                int source = (flip ? texture.Height - 1 - y : y) * texture.Width * 4;
                int target = y * texture.Width * 4;
                for (int i = 0; i < texture.Width * 4; i++) image.Pixels[target + i] = bytes[source + i] / 255f;
            }
            return image;
        }

        // A linear HDR render texture, sRGB-encoded for viewing, rows top first.
        static Image ReadLinearImage(GpuTexture texture)
        {
            var floats = texture.ReadFloats();
            var image = new Image(texture.Width, texture.Height);
            for (int y = 0; y < texture.Height; y++)
            {
                int source = (texture.Height - 1 - y) * texture.Width * 4;
                int target = y * texture.Width * 4;
                for (int i = 0; i < texture.Width * 4; i++)
                {
                    float v = floats[source + i];
                    if (float.IsNaN(v)) throw new InvalidOperationException($"NaN in a {texture.Width}x{texture.Height} render texture");
                    image.Pixels[target + i] = (i & 3) == 3 ? Mathf.Clamp01(v) : Mathf.Clamp01(Tools.Preview.Scene.ColorSpace.LinearToSrgb(v));
                }
            }
            return image;
        }

        // Reversed-Z depth of the simulated camera -> eye depth in whole millimetres (ARCore's DEPTH16 unit), 0 where
        // nothing was drawn; per frame pixel, rows top first.
        float[] EyeDepthMillimetres(Matrix4x4 projection)
        {
            int ss = _targets.Supersampling, w = _targets.Width, h = _targets.Height;
            var depth = _targets.WorldDepth.ReadFloats();
            var mm = new float[w * h];
            float p22 = projection.m22, p23 = projection.m23;
            for (int y = 0; y < h; y++)
            {
                int sy = (h - 1 - y) * ss + ss / 2;
                for (int x = 0; x < w; x++)
                {
                    float d = depth[sy * w * ss + x * ss + ss / 2];
                    mm[y * w + x] = d <= 0f ? 0f : Mathf.Clamp(Mathf.Round(p23 / (p22 + 1f - 2f * d) * 1000f), 0f, 65535f);
                }
            }
            return mm;
        }

        Image ReadDepthImage(Matrix4x4 projection)
        {
            var mm = EyeDepthMillimetres(projection);
            var image = new Image(_targets.Width, _targets.Height);
            for (int y = 0; y < image.Height; y++)
                for (int x = 0; x < image.Width; x++)
                {
                    float v = mm[y * image.Width + x] / 65535f;
                    image.SetPixel(x, y, v, v, v, 1f);
                }
            return image;
        }

        static float[] M(Matrix4x4 m)
        {
            var f = new float[16];
            for (int i = 0; i < 16; i++) f[i] = m[i];
            return f;
        }

        static float[] V(Vector4 v) => new[] { v.x, v.y, v.z, v.w };
        static float[] V(Vector3 v, float w) => new[] { v.x, v.y, v.z, w };

        public void Dispose()
        {
            _blits?.Dispose();
            _targets?.Dispose();
            foreach (var p in _pipelines.Values) p.Pipeline.Dispose();
            foreach (var m in _meshes.Values) m.Dispose();
            foreach (var t in _textures.Values) t.Dispose();
            foreach (var t in _defaultTextures.Values) t.Dispose();
            _pipelines.Clear();
            _meshes.Clear();
            _textures.Clear();
            _defaultTextures.Clear();
            if (_ownsGpu) _gpu.Dispose();
        }
    }
}
