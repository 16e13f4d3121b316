using System;
using System.Collections.Generic;
using UnityEngine.Emulation;
using UnityEngine.SubsystemsImplementation;
using UnityEngine.XR.ARSubsystems;

namespace UnityEngine.XR.ARFoundation
{
    // The XR plug-in the simulated phone has loaded (XR Plug-in Management's active loader): none (the Editor
    // without XR Simulation, a desktop), ARCore 6.0.7, or AR Foundation 6.0.8's XR Simulation.
    internal enum SimulatedProvider
    {
        None,
        ARCore,
        XRSimulation,
    }

    // A surface the simulated phone finds: a rectangle in session space (the XROrigin's trackables space) whose
    // pose's up is its normal and whose size is its extent along the pose's right (x) and forward (z).
    internal sealed class SimulatedSurface
    {
        internal ulong trackableId;
        internal string name;
        internal Pose pose;
        internal Vector2 size;

        internal bool horizontal => Vector3.Angle(pose.up, Vector3.up) < 1e-3f || Vector3.Angle(pose.up, Vector3.down) < 1e-3f;

        internal BoundedPlane ToBoundedPlane() => new BoundedPlane(trackableId, pose, Vector2.zero, size, horizontal);

        // Within the plane's rectangle (its polygon and its bounds: a simulated plane is a rectangle).
        internal bool Contains(Vector3 sessionPoint)
        {
            Vector3 local = Quaternion.Inverse(pose.rotation) * (sessionPoint - pose.position);
            return Mathf.Abs(local.x) <= size.x * 0.5f && Mathf.Abs(local.z) <= size.y * 0.5f;
        }
    }

    // The simulated phone and its XR provider, for the preview and the tests (internal: not Unity's API). What the
    // device has (AR support, the camera image, the display and projection matrices, the light estimate, image
    // stabilization, depth, the surfaces it finds) is set here; the provider's state (the subsystems, what the
    // managers requested) lives here too, as a real provider's lives in native code. Engine.Reset puts it all back.
    internal static class ARSimulation
    {
        static ARSimulation()
        {
            Reset();
            Engine.resetHandlers += Reset;
        }

        #region The device (set by the preview and the tests)

        internal static SimulatedProvider provider;

        // ARCore's availability check: Supported and installed (SessionAvailability.Supported | Installed) or not.
        internal static bool supported;

        // Frames the availability check takes (ARCore asks Google Play Services for AR asynchronously).
        internal static int availabilityCheckFrames;

        // Frames the running session spends initializing (tracking Limited) before it tracks.
        internal static int initializingFrames;

        // Tracking lost (TrackingState.Limited) while true, once the session runs: ARSession goes back to SessionInitializing.
        internal static bool trackingLimited;

        // The camera image (ARCore: the external OES texture the background material samples). Null: a default
        // mid-grey image the emulation makes the first time a frame needs one.
        internal static Texture2D cameraTexture;

        internal static Matrix4x4 displayMatrix;

        // The camera's projection as the device computes it from its intrinsics. Null: a perspective of
        // verticalFieldOfView at the screen's aspect with the AR camera's near and far planes (XRCameraParams).
        internal static Matrix4x4? projectionMatrix;
        internal static float verticalFieldOfView;

        // What the device can estimate (currentLightEstimation = requested & this) and the estimate it measures;
        // a frame carries only the fields of the current modes.
        internal static LightEstimation supportedLightEstimation;
        internal static ARLightEstimationData lightEstimate;

        internal static bool imageStabilizationSupported;

        // Environment depth (ARCore's Depth API): the device has it, and the depth image.
        internal static bool environmentDepthSupported;
        internal static Texture2D environmentDepthTexture;

        internal static readonly List<SimulatedSurface> surfaces = new List<SimulatedSurface>();

        static ulong s_NextTrackableId;

        internal static SimulatedSurface AddHorizontalSurface(string name, Vector3 center, Vector2 size)
            => AddSurface(name, new Pose(center, Quaternion.identity), size);

        internal static SimulatedSurface AddSurface(string name, Pose pose, Vector2 size)
        {
            var surface = new SimulatedSurface { trackableId = ++s_NextTrackableId, name = name, pose = pose, size = size };
            surfaces.Add(surface);
            return surface;
        }

        // A room's floor 1.4 m below the phone held at the origin, and a table top.
        internal static SimulatedSurface AddFloor() => AddHorizontalSurface("Floor", new Vector3(0f, -1.4f, 0f), new Vector2(4f, 4f));
        internal static SimulatedSurface AddTable() => AddHorizontalSurface("Table", new Vector3(0f, -0.65f, 1.2f), new Vector2(1.2f, 0.8f));

        // The background shader the provider's camera material uses; null: the emulation's stand-in of it (the
        // shader's name and Properties block, as the provider's package declares them).
        internal static Shader backgroundShader;

        internal static void Reset()
        {
            provider = SimulatedProvider.ARCore;
            supported = false;
            availabilityCheckFrames = 1;
            initializingFrames = 2;
            trackingLimited = false;
            cameraTexture = null;
            s_DefaultCameraTexture = null;
            displayMatrix = Matrix4x4.identity;
            projectionMatrix = null;
            verticalFieldOfView = 60f;
            supportedLightEstimation = LightEstimation.AmbientIntensity | LightEstimation.AmbientColor
                | LightEstimation.AmbientSphericalHarmonics | LightEstimation.MainLightDirection | LightEstimation.MainLightIntensity;
            lightEstimate = DefaultLightEstimate();
            imageStabilizationSupported = false;
            environmentDepthSupported = false;
            environmentDepthTexture = null;
            surfaces.Clear();
            anchors.Clear();
            s_NextTrackableId = 0;
            backgroundShader = null;

            sessionState = ARSessionState.None;
            s_SessionFrames = 0;
            s_Subsystems.Clear();
            s_Descriptors.Clear();
            requestedLightEstimation = LightEstimation.None;
            imageStabilizationRequested = false;
            autoFocusRequested = true;
            requestedBackgroundRenderingMode = CameraBackgroundRenderingMode.Any;
            s_CameraMaterials.Clear();
            s_Shaders.Clear();
            frameTextures.Clear();
            framePropertyIds.Clear();
            ARCameraBackground.OnCameraRenderingModeChanged = null;
        }

        // An indoor room: a light from above and in front, ambient grey. ARCore's Ambient Intensity mode reports
        // the pixel intensity (averageBrightness) and a colour correction in gamma space; its Environmental HDR
        // mode the main light's direction, colour and intensity and the ambient spherical harmonics.
        static ARLightEstimationData DefaultLightEstimate()
        {
            var sh = new Rendering.SphericalHarmonicsL2();
            for (int rgb = 0; rgb < 3; rgb++) sh[rgb, 0] = 0.6f;
            return new ARLightEstimationData
            {
                averageBrightness = 0.45f,
                colorCorrection = new Color(0.95f, 1f, 0.9f, 1f),
                mainLightDirection = new Vector3(0.3f, -0.9f, 0.3f).normalized,
                mainLightColor = new Color(1f, 0.96f, 0.9f, 1f),
                mainLightIntensityLumens = 900f,
                ambientSphericalHarmonics = sh,
            };
        }

        #endregion

        #region The provider: subsystems

        internal static ARSessionState sessionState;

        static readonly Dictionary<Type, SubsystemWithProvider> s_Subsystems = new Dictionary<Type, SubsystemWithProvider>();
        static readonly Dictionary<SubsystemWithProvider, SubsystemDescriptorWithProvider> s_Descriptors = new Dictionary<SubsystemWithProvider, SubsystemDescriptorWithProvider>();

        // The loaded provider's subsystem of this type (one instance, shared by every manager, as XR Plug-in
        // Management's loader creates one), or null where no provider is loaded. ARCore and XR Simulation both
        // provide session, camera, occlusion, plane and raycast subsystems.
        internal static TSubsystem GetSubsystem<TSubsystem>() where TSubsystem : SubsystemWithProvider
        {
            if (provider == SimulatedProvider.None) return null;
            if (s_Subsystems.TryGetValue(typeof(TSubsystem), out SubsystemWithProvider existing)) return (TSubsystem)existing;
            SubsystemWithProvider created;
            SubsystemDescriptorWithProvider descriptor;
            if (typeof(TSubsystem) == typeof(XRSessionSubsystem)) { created = new XRSessionSubsystem(); descriptor = new XRSessionSubsystemDescriptor(); }
            else if (typeof(TSubsystem) == typeof(XRCameraSubsystem)) { created = new XRCameraSubsystem(); descriptor = new XRCameraSubsystemDescriptor(); }
            else if (typeof(TSubsystem) == typeof(XRPlaneSubsystem)) { created = new XRPlaneSubsystem(); descriptor = new XRPlaneSubsystemDescriptor(); }
            else if (typeof(TSubsystem) == typeof(XRRaycastSubsystem)) { created = new XRRaycastSubsystem(); descriptor = new XRRaycastSubsystemDescriptor(); }
            else if (typeof(TSubsystem) == typeof(XRAnchorSubsystem)) { created = new XRAnchorSubsystem(); descriptor = new XRAnchorSubsystemDescriptor(); }
            else if (typeof(TSubsystem) == typeof(XROcclusionSubsystem))
            {
                var occlusionDescriptor = new XROcclusionSubsystemDescriptor
                {
                    m_EnvironmentDepthImageSupported = EnvironmentDepthSupport,
                    // ARCore: "Confidence and smoothing is implicitly supported if environment depth is supported."
                    m_EnvironmentDepthTemporalSmoothingSupported = EnvironmentDepthSupport,
                };
                created = new XROcclusionSubsystem { m_Descriptor = occlusionDescriptor };
                descriptor = occlusionDescriptor;
            }
            else return null;
            s_Subsystems[typeof(TSubsystem)] = created;
            s_Descriptors[created] = descriptor;
            return (TSubsystem)created;
        }

        internal static SubsystemDescriptorWithProvider DescriptorOf(SubsystemWithProvider subsystem)
            => subsystem != null && s_Descriptors.TryGetValue(subsystem, out SubsystemDescriptorWithProvider d) ? d : null;

        // ARCore answers from its session (UnityARCore_OcclusionProvider_DoesSupportEnvironmentDepth): Unknown until
        // the session runs. XR Simulation always has depth (of its simulated environment).
        static Supported EnvironmentDepthSupport()
        {
            if (provider == SimulatedProvider.XRSimulation) return Supported.Supported;
            if (sessionState < ARSessionState.SessionInitializing) return Supported.Unknown;
            return environmentDepthSupported ? Supported.Supported : Supported.Unsupported;
        }

        internal static bool IsRunning(SubsystemWithProvider subsystem) => subsystem switch
        {
            XRSessionSubsystem s => s.m_Running,
            XRCameraSubsystem c => c.m_Running,
            XRPlaneSubsystem p => p.m_Running,
            XRRaycastSubsystem r => r.m_Running,
            XRAnchorSubsystem a => a.m_Running,
            XROcclusionSubsystem o => o.m_Running,
            _ => false,
        };

        // SubsystemWithProvider.Start / Stop.
        internal static void SetRunning(SubsystemWithProvider subsystem, bool running)
        {
            switch (subsystem)
            {
                case XRSessionSubsystem s:
                    if (!s.m_Running && running) s_SessionFrames = 0;
                    s.m_Running = running;
                    break;
                case XRCameraSubsystem c: c.m_Running = running; break;
                case XRPlaneSubsystem p: p.m_Running = running; break;
                case XRRaycastSubsystem r: r.m_Running = running; break;
                case XRAnchorSubsystem a: a.m_Running = running; break;
                case XROcclusionSubsystem o: o.m_Running = running; break;
            }
        }

        #endregion

        #region The provider: session

        static int s_SessionFrames;

        // XRSessionSubsystem.Update then trackingState: Limited while initializing (or while tracking is lost).
        internal static bool UpdateSessionTracking()
        {
            s_SessionFrames++;
            return s_SessionFrames > initializingFrames && !trackingLimited;
        }

        // XRSessionSubsystem.Reset: tracking starts over.
        internal static void ResetSession() => s_SessionFrames = 0;

        internal static bool sessionRunning
        {
            get
            {
                XRSessionSubsystem session = provider == SimulatedProvider.None ? null : GetSubsystem<XRSessionSubsystem>();
                return session != null && session.m_Running;
            }
        }

        #endregion

        #region The provider: camera

        internal static LightEstimation requestedLightEstimation;
        internal static bool imageStabilizationRequested;
        internal static bool autoFocusRequested;
        internal static CameraBackgroundRenderingMode requestedBackgroundRenderingMode;

        internal static LightEstimation currentLightEstimation => requestedLightEstimation & supportedLightEstimation;

        internal static bool imageStabilizationEnabled => imageStabilizationRequested && imageStabilizationSupported;

        // ARCore 6.0.7 (ARCoreCameraSubsystem.currentBackgroundRenderingMode): Any and BeforeOpaques render before
        // opaques, AfterOpaques after. XR Simulation maps the request the same way.
        internal static XRCameraBackgroundRenderingMode currentBackgroundRenderingMode
            => requestedBackgroundRenderingMode == CameraBackgroundRenderingMode.AfterOpaques
                ? XRCameraBackgroundRenderingMode.AfterOpaques
                : XRCameraBackgroundRenderingMode.BeforeOpaques;

        // ARCore: "_MainTex" (ARCoreCameraSubsystem.k_MainTexPropertyName); XR Simulation: "_TextureSingle"
        // (SimulationCameraSubsystem.k_TextureSinglePropertyName).
        internal static string cameraTexturePropertyName => provider == SimulatedProvider.XRSimulation ? "_TextureSingle" : "_MainTex";

        // ARCore: "Unlit/ARCoreBackground" before opaques, "Unlit/ARCoreBackground/AfterOpaques" after;
        // XR Simulation: "Unlit/Simulation Background Simple".
        internal static string BackgroundShaderName(XRCameraBackgroundRenderingMode mode)
            => provider == SimulatedProvider.XRSimulation ? "Unlit/Simulation Background Simple"
                : mode == XRCameraBackgroundRenderingMode.AfterOpaques ? "Unlit/ARCoreBackground/AfterOpaques" : "Unlit/ARCoreBackground";

        static readonly Dictionary<string, Material> s_CameraMaterials = new Dictionary<string, Material>();
        static readonly Dictionary<string, Shader> s_Shaders = new Dictionary<string, Shader>();

        // XRCameraSubsystem.cameraMaterial: created on first use (XRCameraSubsystem.Provider.CreateCameraMaterial),
        // one per rendering mode for ARCore, then kept.
        internal static Material CameraMaterial()
        {
            string shaderName = BackgroundShaderName(currentBackgroundRenderingMode);
            if (s_CameraMaterials.TryGetValue(shaderName, out Material material) && material != null) return material;
            material = new Material(FindBackgroundShader(shaderName)) { name = shaderName };
            s_CameraMaterials[shaderName] = material;
            return material;
        }

        static Shader FindBackgroundShader(string shaderName)
        {
            if (backgroundShader != null) return backgroundShader;
            if (s_Shaders.TryGetValue(shaderName, out Shader shader) && shader != null) return shader;
            // The Properties blocks of ARCore 6.0.7's ARCoreBackground.shader and AR Foundation 6.0.8's
            // SimulationBackgroundSimple.shader.
            var properties = provider == SimulatedProvider.XRSimulation
                ? new[] { Texture2DProperty("_TextureSingle", "white"), Texture2DProperty("_TextureSingleDepth", "black") }
                : new[] { Texture2DProperty("_MainTex", "white"), Texture2DProperty("_EnvironmentDepth", "black") };
            var keywords = provider == SimulatedProvider.XRSimulation
                ? new[] { "XR_SIMULATION_DEPTH_ENABLED" }
                : new[] { "ARCORE_ENVIRONMENT_DEPTH_ENABLED", "ARCORE_IMAGE_STABILIZATION_ENABLED" };
            shader = Shader.Create(shaderName, properties, keywords, 1000);
            shader.hideFlags = HideFlags.HideAndDontSave;
            s_Shaders[shaderName] = shader;
            return shader;
        }

        static ShaderProperty Texture2DProperty(string name, string defaultTexture)
            => new ShaderProperty { name = name, kind = ShaderPropertyKind.Texture, defaultTexture = defaultTexture };

        static Texture2D s_DefaultCameraTexture;

        internal static Texture2D currentCameraTexture
        {
            get
            {
                if (cameraTexture != null) return cameraTexture;
                if (s_DefaultCameraTexture == null)
                {
                    s_DefaultCameraTexture = new Texture2D(64, 36) { name = "ARSimulation Camera Image", hideFlags = HideFlags.HideAndDontSave };
                    for (int y = 0; y < 36; y++)
                    for (int x = 0; x < 64; x++)
                        s_DefaultCameraTexture.SetPixel(x, y, new Color(0.5f, 0.5f, 0.5f, 1f));
                    s_DefaultCameraTexture.Apply();
                }
                return s_DefaultCameraTexture;
            }
        }

        // The lists one frame's event hands over, reused every frame as AR Foundation's ARCameraManager reuses its
        // static s_Textures and s_PropertyIds.
        internal static readonly List<Texture2D> frameTextures = new List<Texture2D>();
        internal static readonly List<int> framePropertyIds = new List<int>();

        // XRCameraSubsystem.TryGetLatestFrame: the camera runs and the session tracks (the emulation hands no frame
        // before tracking, nor after it is lost).
        internal static bool TryGetLatestFrame(XRCameraSubsystem camera)
            => camera != null && camera.m_Running && sessionRunning && sessionState == ARSessionState.SessionTracking;

        // The frame's light estimate: the device's estimate, only the fields of the current modes (AR Foundation's
        // LightEstimation: AmbientIntensity = averageBrightness / averageIntensityInLumens, AmbientColor =
        // colorCorrection / averageColorTemperature, MainLightDirection, MainLightIntensity = the main light's
        // intensity, brightness and colour, AmbientSphericalHarmonics).
        internal static ARLightEstimationData FrameLightEstimate()
        {
            LightEstimation current = currentLightEstimation;
            ARLightEstimationData device = lightEstimate;
            var data = new ARLightEstimationData();
            if ((current & LightEstimation.AmbientIntensity) != 0)
            {
                data.averageBrightness = device.averageBrightness;
                data.averageIntensityInLumens = device.averageIntensityInLumens;
            }
            if ((current & LightEstimation.AmbientColor) != 0)
            {
                data.colorCorrection = device.colorCorrection;
                data.averageColorTemperature = device.averageColorTemperature;
            }
            if ((current & LightEstimation.MainLightDirection) != 0)
                data.mainLightDirection = device.mainLightDirection;
            if ((current & LightEstimation.MainLightIntensity) != 0)
            {
                data.mainLightIntensityLumens = device.mainLightIntensityLumens;
                data.averageMainLightBrightness = device.averageMainLightBrightness;
                data.mainLightColor = device.mainLightColor;
            }
            if ((current & LightEstimation.AmbientSphericalHarmonics) != 0)
                data.ambientSphericalHarmonics = device.ambientSphericalHarmonics;
            return data;
        }

        internal static long timestampNs => (long)(PlayerLoop.unscaledTime * 1e9);

        #endregion

        #region The provider: planes and raycasts

        // An anchor the provider keeps: attached to a surface (ARCore's Trackable.createAnchor), it keeps its pose in the
        // surface's space, so it moves when tracking refines the surface.
        internal sealed class SimulatedAnchor
        {
            internal ulong trackableId;
            internal SimulatedSurface surface;
            internal Pose surfacePose;

            internal Pose sessionPose => new Pose(surface.pose.position + surface.pose.rotation * surfacePose.position, surface.pose.rotation * surfacePose.rotation);

            internal XRAnchor ToXRAnchor() => new XRAnchor(trackableId, sessionPose, TrackingState.Tracking);
        }

        internal static readonly List<SimulatedAnchor> anchors = new List<SimulatedAnchor>();

        // XRAnchorSubsystem.TryAttachAnchor: false unless the subsystem runs, the session tracks and the surface is known.
        internal static bool TryAttachAnchor(XRAnchorSubsystem subsystem, ulong surfaceId, Pose sessionPose, out XRAnchor anchor)
        {
            anchor = default;
            SimulatedSurface surface = surfaces.Find(x => x.trackableId == surfaceId);
            if (subsystem == null || !subsystem.m_Running || sessionState != ARSessionState.SessionTracking || surface == null) return false;
            Quaternion inverse = Quaternion.Inverse(surface.pose.rotation);
            var added = new SimulatedAnchor
            {
                trackableId = ++s_NextTrackableId,
                surface = surface,
                surfacePose = new Pose(inverse * (sessionPose.position - surface.pose.position), inverse * sessionPose.rotation),
            };
            anchors.Add(added);
            anchor = added.ToXRAnchor();
            return true;
        }

        // XRAnchorSubsystem.TryRemoveAnchor: false for an anchor the provider does not have.
        internal static bool TryRemoveAnchor(XRAnchorSubsystem subsystem, ulong anchorId)
            => subsystem != null && subsystem.m_Running && anchors.RemoveAll(a => a.trackableId == anchorId) > 0;

        // What the plane subsystem reports: every surface, once the session tracks, if its detection mode is requested.
        internal static IEnumerable<SimulatedSurface> DetectedSurfaces(XRPlaneSubsystem planes)
        {
            if (planes == null || !planes.m_Running || sessionState != ARSessionState.SessionTracking) yield break;
            foreach (SimulatedSurface s in surfaces)
            {
                PlaneDetectionMode needed = s.horizontal ? PlaneDetectionMode.Horizontal
                    : Mathf.Abs(Vector3.Dot(s.pose.up, Vector3.up)) < 1e-3f ? PlaneDetectionMode.Vertical
                    : PlaneDetectionMode.NotAxisAligned;
                if ((planes.m_RequestedDetectionMode & needed) != 0) yield return s;
            }
        }

        internal struct SessionHit
        {
            internal SimulatedSurface surface;
            internal Pose pose;
            internal float distance;
            internal TrackableType hitType;
        }

        // XRRaycastSubsystem.Raycast(ray) in session space, as ARCore's hit test against its planes: a ray hits a
        // plane from the side its normal faces, in front of the ray's origin; the hit is PlaneWithinPolygon where
        // the point is within the plane's polygon, PlaneWithinBounds within its bounds (a simulated plane's polygon
        // is its bounding rectangle), PlaneWithinInfinity anywhere on the infinite plane, each where requested;
        // the hit's pose is at the point with the plane's rotation. Only while the session tracks.
        internal static List<SessionHit> Raycast(XRRaycastSubsystem raycasts, Ray sessionRay, TrackableType types)
        {
            var hits = new List<SessionHit>();
            if (raycasts == null || !raycasts.m_Running || sessionState != ARSessionState.SessionTracking) return hits;
            foreach (SimulatedSurface s in surfaces)
            {
                Vector3 normal = s.pose.up;
                float facing = Vector3.Dot(sessionRay.direction, normal);
                if (facing >= 0f) continue;
                float t = Vector3.Dot(s.pose.position - sessionRay.origin, normal) / facing;
                if (t < 0f) continue;
                Vector3 point = sessionRay.origin + sessionRay.direction * t;
                bool inside = s.Contains(point);
                TrackableType hitType;
                if (inside && (types & TrackableType.PlaneWithinPolygon) != 0) hitType = TrackableType.PlaneWithinPolygon;
                else if (inside && (types & TrackableType.PlaneWithinBounds) != 0) hitType = TrackableType.PlaneWithinBounds;
                else if ((types & TrackableType.PlaneWithinInfinity) != 0) hitType = TrackableType.PlaneWithinInfinity;
                else continue;
                hits.Add(new SessionHit { surface = s, pose = new Pose(point, s.pose.rotation), distance = t, hitType = hitType });
            }
            return hits;
        }

        #endregion
    }
}
