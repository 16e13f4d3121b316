using System;
using System.Collections.Generic;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Vulkan;
using UnityEngine;

namespace SailingPlus.ARWater.Tools.Preview
{
    // The water's effects, as WaterSurface's toggles (and the paper's per-effect figures) choose them.
    public sealed class Effects
    {
        public bool Water = true;            // draw the water at all (off: camera image + virtual objects + caustics)
        public bool Distortion = true;       // _DISTORTION: flow-distorted normals; off = the paper's base shader
        public bool Refraction = true;       // _REFRACTION
        public ReflectionMode Reflection = ReflectionMode.Planar;  // _REFLECTION_OFF / _PLANAR / _ANALYTIC
        public bool Caustics = true;         // caustics: the water's own (_CAUSTICS on the water), or the plane's with CausticsTarget Plane
        public CausticsTarget CausticsTarget = CausticsTarget.Water;  // WaterSurface's: Plane, the CausticsPlane draws them (its _CAUSTICS)
        public bool VirtualObjects = true;   // the boats, cube and capsule
        public string[] OnlyGroups;          // with VirtualObjects: draw only these ("boat 1".."boat 3", "cube", "capsule"); null: all

        public Effects Clone()
        {
            var c = (Effects)MemberwiseClone();
            c.OnlyGroups = (string[])OnlyGroups?.Clone();
            return c;
        }

        public override string ToString() =>
            $"water {(Water ? "on" : "off")}, distortion {On(Distortion)}, refraction {On(Refraction)}, reflection {Reflection.ToString().ToLowerInvariant()}, caustics {On(Caustics)}{(Caustics && CausticsTarget == CausticsTarget.Plane ? " (plane)" : "")}, objects {On(VirtualObjects)}";

        static string On(bool b) => b ? "on" : "off";
    }

    // Where the phone is: its position, what it looks at, roll, and its lens (an AR-like off-centre frustum).
    public sealed class CameraPose
    {
        public string Name = "pose";
        public Vector3 Position;
        public Vector3 Target;
        public float Roll;
        public float VerticalFov = 64f;                          // degrees, along the portrait screen's long axis
        public Vector2 PrincipalOffset = new Vector2(0.02f, -0.015f);
        public float Near = 0.1f;                                 // AR Foundation's AR camera defaults
        public float Far = 20f;

        public CameraPose Clone() => (CameraPose)MemberwiseClone();

        public Quaternion Rotation
        {
            get
            {
                Vector3 forward = Target - Position;
                if (forward.sqrMagnitude < 1e-10f) forward = Vector3.forward;
                Vector3 up = Mathf.Abs(Vector3.Dot(forward.normalized, Vector3.up)) > 0.999f ? Vector3.forward : Vector3.up;
                return Quaternion.LookRotation(forward, up) * Quaternion.Euler(0f, 0f, Roll);
            }
        }

        public override string ToString() => $"{Name} at ({Position.x:0.##}, {Position.y:0.##}, {Position.z:0.##}) looking at ({Target.x:0.##}, {Target.y:0.##}, {Target.z:0.##})";
    }

    [Flags]
    public enum Captures
    {
        Frame = 0,
        CameraImage = 1,      // the simulated phone camera image (what ARCore would deliver)
        Depth = 2,            // the simulated depth image, millimetres (as ARCore's DEPTH16)
        CameraFeed = 4,       // _ARWaterCameraFeedTex (ARCameraFeed's reduced copy)
        Reflection = 8,       // _ReflectionTex
        OpaqueTexture = 16,   // _CameraOpaqueTexture
        CausticsLayer = 32,   // the caustics fragments alone (colour, alpha), unblended, over transparent black
        Coverage = 64,        // FrameResult.WaterFragments / CausticsFragments: pixels each surface shades (the bench's estimate)
        All = CameraImage | Depth | CameraFeed | Reflection | OpaqueTexture | CausticsLayer | Coverage,
    }

    // Deliberate mistakes the property tests plant to show that they catch them. None in normal use.
    public enum PlantedFault
    {
        None,
        ReflectionNotMirrored,    // the reflection camera uses the main camera's view (no mirror, no oblique plane)
        WaterOversized,           // the water quad drawn 25 % larger than the water
        FrozenJump,               // _FlowPhase.yz (the jump base) left at 0: the flow jumps at every phase wrap
        CausticsOpaque,           // the caustics plane drawn without its blend (painted over the ground, not added)
        SinglePrecisionClock,     // _FlowPhase from a float clock instead of WaterClock's double one
        DepthHoleAsFarDistance,   // the depth image's holes (DepthHoleFraction) hold an estimate just short of the far plane, not "unknown"
        ReflectionAlphaIgnored,   // the reflection texture cleared to opaque black: empty texels reflect black (today's water)
        RefractionLeaks,          // the water without its leak test (no _REFRACTION_DEPTH): the offset lookup shows objects in front
        HardOutline,              // _OutlineFade forced to 0: the water ends in a hard edge
        DepthImageWithheld,       // the depth tier without the real world's depth image (EnvironmentDepthImage): the water draws over virtual objects within the band
        CausticsAfterOpaques,     // the caustics plane drawn after the virtual opaques whatever its queue: with depth its light falls on hulls within the band
    }

    // What made the ripples of a frame: one of the scene's boats (a RippleSource at its waterline) sailing in a straight
    // line at Velocity, at its placement at time Arrives, and drops (WaterRipples.Drop: the sample's taps).
    public sealed class RippleHistory
    {
        public string Boat = "boat 1";
        public Vector3 Velocity;
        public double Arrives;
        public readonly List<(double time, Vector3 point, float height)> Drops = new List<(double, Vector3, float)>();

        public Vector3 Offset(double time) => Velocity * (float)(time - Arrives);

        public RippleHistory Clone()
        {
            var c = new RippleHistory { Boat = Boat, Velocity = Velocity, Arrives = Arrives };
            c.Drops.AddRange(Drops);
            return c;
        }
    }

    // Everything one preview frame depends on. Defaults are the package's component defaults (WaterSurface,
    // PlanarReflection, CausticsPlane, ARCameraFeed, BackgroundPlane) and URP's asset defaults.
    public sealed class FrameSettings
    {
        public int Width = 270;
        public int Height = 600;
        public double Time;
        public CameraPose Pose = CameraPath.Default;
        public Effects Effects = new Effects();

        // Material overrides on top of the .shader Properties defaults (name -> values; colours as authored, sRGB).
        public Dictionary<string, float[]> Water = new Dictionary<string, float[]>(StringComparer.Ordinal);
        public Dictionary<string, float[]> Caustics = new Dictionary<string, float[]>(StringComparer.Ordinal);

        public float ReflectionScale = 0.5f;          // PlanarReflection._textureScale
        public float ClipPlaneOffset = 0.01f;         // PlanarReflection._clipPlaneOffset
        public float BackgroundRadius = 2f;           // PlanarReflection._backgroundRadius
        public float BackgroundHeight = 0.5f;         // PlanarReflection._backgroundHeight
        public float BackgroundMinimumSize = 1f;      // BackgroundPlane._minimumSize
        public float CameraFeedScale = 0.5f;          // ARCameraFeed._scale
        public float CausticsDepth = 0.2f;            // CausticsPlane._depth (the lookup's _CausticsDepth; the quad lies just under the water)
        public bool OpaqueTexture = true;             // URP asset "Opaque Texture"; off: the water refracts the feed (_REFRACTION_FEED)
        // URP asset "Depth Texture" (the sample's is on): with the opaque texture, copied After Opaques and the water's
        // leak test (_REFRACTION_DEPTH); off: the offset lookup may show virtual objects in front of the water.
        public bool DepthTexture = true;
        // Outside Play Mode (the Editor's Scene and Game views): only the [ExecuteAlways] components run.
        public bool EditMode;
        public int OpaqueDownsampling = 2;            // URP asset "Opaque Downsampling": 2x Bilinear is URP's default; 1 = none
        // ARWaterDepth's level for the AR camera: None = a phone without depth (the paper's); DepthBuffer = occlusion only
        // (the background writes the simulated depth image into the depth buffer); DepthTexture = also URP's depth
        // texture copied After Opaques and the water's _DEPTH variant (preview --depth).
        public EnvironmentDepthLevel EnvironmentDepth = EnvironmentDepthLevel.None;
        // The left fraction of the frame where the simulated depth image has no estimate (ARCore's 0): the background
        // writes the far clip value there, as ARCoreBackground.shader does for holes and before the first depth image.
        public float DepthHoleFraction = 0f;

        public int CameraSupersampling = 2;           // the simulated camera renders the room at this scale, then filters
        public float SensorNoise = 0.012f;
        public Captures Capture = Captures.Frame;
        public PlantedFault Fault = PlantedFault.None;
        // A WaterRipples on the water and what disturbed it since time 0 (the frame then replays that history); null:
        // none, as the package's prefab has (every golden image).
        public RippleHistory Ripples;

        public FrameSettings Clone()
        {
            var c = (FrameSettings)MemberwiseClone();
            c.Pose = Pose.Clone();
            c.Effects = Effects.Clone();
            c.Water = new Dictionary<string, float[]>(Water, StringComparer.Ordinal);
            c.Caustics = new Dictionary<string, float[]>(Caustics, StringComparer.Ordinal);
            c.Ripples = Ripples?.Clone();
            return c;
        }

        public void Validate()
        {
            if (Width < 8 || Height < 8 || Width > 4096 || Height > 4096) throw new ArgumentException($"image size {Width}x{Height} is outside 8..4096 pixels per side");
            if (double.IsNaN(Time) || double.IsInfinity(Time)) throw new ArgumentException("time must be a finite number of seconds");
            if (CameraSupersampling < 1 || CameraSupersampling > 4) throw new ArgumentException("camera supersampling must be 1 to 4");
            if (OpaqueDownsampling != 1 && OpaqueDownsampling != 2 && OpaqueDownsampling != 4) throw new ArgumentException("opaque downsampling must be 1, 2 or 4 (URP's None, 2x, 4x)");
            if (!(Pose.Near > 0f) || !(Pose.Far > Pose.Near)) throw new ArgumentException($"camera near/far {Pose.Near}/{Pose.Far} must satisfy 0 < near < far");
            if (!(DepthHoleFraction >= 0f && DepthHoleFraction <= 1f)) throw new ArgumentException($"depth hole fraction {DepthHoleFraction} must be in [0, 1]");
            if (!(Pose.VerticalFov > 1f && Pose.VerticalFov < 170f)) throw new ArgumentException($"vertical field of view {Pose.VerticalFov} must be in (1, 170) degrees");
        }
    }

    public readonly record struct PassTiming(string Pass, double Milliseconds);

    // One rendered frame: the image as the phone would show it (row 0 = top, 8-bit sRGB values as floats), the
    // requested intermediates, and per-pass device times (each pass is submitted and waited for on its own).
    public sealed class FrameResult
    {
        public Image Frame;
        // With FrameSettings.Ripples: the simulation's cells and the ripple shader's passes the frame itself ran.
        public long RippleCells;
        public int RippleStepPasses, RippleSourcePasses;
        public Image CameraImage;
        public Image Depth;              // RGB = millimetres / 65535 (0 = no depth), as a 16-bit PNG stores it
        public Image CameraFeed;
        public Image Reflection;         // the reflection as the water reads it: the rendered part resampled into the full texture
        public Image ReflectionTexture;  // the texture PlanarReflection rendered, as it is (rows top first)
        public TextureFormat ReflectionTextureFormat; // its format on lavapipe (PreviewRenderer.ReflectionTargetFormat)
        public Image OpaqueTexture;
        public float[] CausticsLayer;    // linear RGBA per pixel, rows top first: what the caustics fragments output
        public UnityCamera Camera;
        public bool ReflectionRendered;
        // The reflection texture PlanarReflection rendered (ReflectionTexture) covers ReflectionViewport ([0,1], y up,
        // from the remap the water got) of a full texture of ReflectionFullSize (ReflectionViewport.Choose).
        public UnityEngine.Vector2Int ReflectionFullSize;
        public UnityEngine.Rect ReflectionViewport;
        public UnityEngine.Vector4 ReflectionUVTransform;
        public string ReflectionNote;    // why the planar reflection was skipped, if it was
        public CameraFeedReaders FeedReaders;   // what read the camera-feed copy (None: ARCameraFeed skipped it)
        public float FeedScale;                  // the copy's scale for those readers (CameraFeedDemand.Scale)
        // URP's depth texture was copied after the opaques: for refraction's leak test or the depth tier.
        public bool DepthTextureCopied;
        public IReadOnlyList<string> PackageLog; // what the package's components logged while they decided the frame
        // Captures.Coverage: pixels of the main camera the water and the caustics plane shade (their mesh drawn alone,
        // depth-tested against the frame's opaques; a pixel counts once); -1 when not captured or not drawn.
        public long WaterFragments = -1, CausticsFragments = -1;
        // The water's part of the main camera's view (ScreenBounds, grown by the water's _ReflectionDistortion): what a
        // reflection rendered only where the water is would draw. WaterInView false: nothing.
        public bool WaterInView;
        public UnityEngine.Rect WaterViewport;
        public int NormalMapMipLevel;
        public IReadOnlyList<PassTiming> Timings;

        public double TotalMilliseconds
        {
            get
            {
                double t = 0;
                foreach (var p in Timings) t += p.Milliseconds;
                return t;
            }
        }
    }
}
