using System;
using System.Runtime.InteropServices;
using UnityEngine;
using UnityEngine.Events;
using UnityEngine.Rendering;
using UnityEngine.XR.ARFoundation;
using UnityEngine.XR.ARSubsystems;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// Copies the AR camera image, on frames something reads it, into a screen-aligned texture for the background
    /// plane, the analytic reflection and the refraction without URP's opaque texture.
    /// </summary>
    // The recipe is AR Foundation 6.0.8's own: image-capture.md "Access images via GPU" (CpuImageSamples.cs, GPU_Blit),
    // after the camera subsystem's before-background-render event (AddBeforeBackgroundRenderHandler). Details:
    // components.md.
    [DisallowMultipleComponent]
    [RequireComponent(typeof(Camera), typeof(ARCameraBackground))]
    [AddComponentMenu("Sailing+/AR Water/AR Camera Feed")]
    public sealed partial class ARCameraFeed : MonoBehaviour
    {
        /// <summary>The copy (null until the first frame was copied, and while disabled).</summary>
        public RenderTexture texture => _texture;

        /// <summary>
        /// What keeps the camera image from being copied (<see cref="CameraFeedProblems.None"/> when nothing does).
        /// </summary>
        public CameraFeedProblems problems => _problems;

        /// <summary>Whether this frame's image was copied.</summary>
        public bool isCopying => _copying;

        /// <summary>
        /// What read the copy in the last frame that had a reader (CameraFeedDemand); None: the copy is skipped.
        /// </summary>
        public CameraFeedReaders readers => _readers;

        /// <summary>This frame's copy was skipped because nothing reads it (the last copy stays bound).</summary>
        public bool isUnread => _unread;

        Camera _camera;
        ARCameraBackground _background;
        ARCameraManager _manager;
        CommandBuffer _command;
        RenderTexture _texture;
        CameraFeedProblems _problems;
        bool _copying;
        bool _unread;
        CameraFeedReaders _readers;
        int _enabledFrame;
        int _imageProperty;
        ProblemReport _report;
        UnityAction _onBeforeRender;
        Action<ARCameraFrameEventArgs> _onFrameReceived;

        delegate void RenderEvent(int eventId);
        static readonly RenderEvent s_BeforeBackgroundRender = BeforeBackgroundRender;
        static readonly IntPtr s_BeforeBackgroundRenderPtr = Marshal.GetFunctionPointerForDelegate(s_BeforeBackgroundRender);
        // Read on the render thread: the subsystem of the camera whose copy is queued.
        static XRCameraSubsystem s_CameraSubsystem;

        [AOT.MonoPInvokeCallback(typeof(RenderEvent))]
        static void BeforeBackgroundRender(int eventId) => s_CameraSubsystem?.OnBeforeBackgroundRender(eventId);

        // Play Mode entered without a domain reload keeps statics: the last session's subsystem is gone.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics() => s_CameraSubsystem = null;

        void OnEnable()
        {
            _camera = GetComponent<Camera>();
            _background = GetComponent<ARCameraBackground>();
            _manager = GetComponent<ARCameraManager>();
            _command ??= new CommandBuffer { name = "Sailing+ AR Water camera feed copy" };
            // After ARCameraBackground set this frame's textures (Update), before the first camera's reflection needs
            // the copy.
            _onBeforeRender ??= OnBeforeRender;
            Application.onBeforeRender += _onBeforeRender;
            _onFrameReceived ??= OnFrameReceived;
            if (_manager != null) _manager.frameReceived += _onFrameReceived;
            _imageProperty = 0;
            // Copies until the readers had a frame to report.
            _enabledFrame = Time.frameCount;
        }

        void OnDisable()
        {
            Application.onBeforeRender -= _onBeforeRender;
            if (_manager != null) _manager.frameReceived -= _onFrameReceived;
            CameraFeedTexture.Withdraw(_texture);
            if (_texture != null)
            {
                _texture.Release();
                ObjectUtility.Destroy(_texture);
                _texture = null;
            }
            _command?.Release();
            _command = null;
            _copying = false;
            _unread = false;
            _readers = CameraFeedReaders.None;
            _report.Reset();
        }

        // The property the provider puts the camera image under (the frame's first texture); no allocation.
        void OnFrameReceived(ARCameraFrameEventArgs args)
        {
            if (args.propertyNameIds != null && args.propertyNameIds.Count > 0) _imageProperty = args.propertyNameIds[0];
        }

        void OnBeforeRender()
        {
            Material material = _background.material;
            int property = _imageProperty != 0 ? _imageProperty : ShaderIDs.ARBackgroundMainTex;
            Texture source = material != null && material.HasProperty(property) ? material.GetTexture(property) : null;
            _problems = CameraFeedRules.Check(ARSession.state, _background.enabled, material != null,
                _manager != null && _manager.imageStabilizationEnabled, source != null);
            if (_report.Changed((int)_problems))
                _report.Report((int)_problems, CameraFeedRules.Describe(_problems), this);

            _copying = CameraFeedRules.CanCopy(_problems, _background.backgroundRenderingEnabled, material != null, source != null);
            _unread = false;
            if (!_copying)
            {
                CameraFeedTexture.Withdraw(_texture);
                return;
            }

            int frame = Time.frameCount;
            int lastFrame = CameraFeedDemand.lastFrame;
            _readers = CameraFeedDemand.Recent(frame, lastFrame, CameraFeedDemand.lastReaders);
            if (!CameraFeedDemand.IsNeeded(frame, lastFrame, _enabledFrame))
            {
                // Nothing reads it: no copy. The last one stays published, so a reader that returns sees that image for
                // the one frame before the copy resumes, not black.
                _copying = false;
                _unread = true;
                return;
            }

            EnsureTexture(CameraFeedDemand.Scale(_scale, _readers, CameraFeedDemand.lastReflectionScale));
            _command.Clear();
            s_CameraSubsystem = _manager != null ? _manager.subsystem : null;
            _command.IssuePluginEvent(s_BeforeBackgroundRenderPtr, 0);
            _command.SetRenderTarget(_texture);
            // A clear first, as in the manual's recipe: on tiled mobile GPUs it also skips loading last frame's pixels.
            _command.ClearRenderTarget(false, true, new Color(0f, 0f, 0f, 0f));
            _command.Blit(source, _texture, material);
            Graphics.ExecuteCommandBuffer(_command);
            CameraFeedTexture.Publish(_texture);
        }

        void EnsureTexture(float scale)
        {
            Vector2Int size = CameraFeedRules.Size(_camera.pixelWidth, _camera.pixelHeight, scale);
            var format = CameraFeedRules.Format(QualitySettings.activeColorSpace == ColorSpace.Linear);
            if (_texture != null && _texture.width == size.x && _texture.height == size.y && _texture.graphicsFormat == format) return;

            // Recreated when the screen turns (width and height swap) or the scale (or its readers' need) changes.
            CameraFeedTexture.Withdraw(_texture);
            if (_texture != null)
            {
                _texture.Release();
                ObjectUtility.Destroy(_texture);
            }
            _texture = new RenderTexture(size.x, size.y, 0, format)
            {
                name = "Sailing+ AR Water Camera Feed",
                hideFlags = HideFlags.HideAndDontSave,
            };
            _texture.Create();
        }
    }
}
