using UnityEngine;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    public sealed partial class ARLightEstimation
    {
        [Header("Links")]
        [SerializeField, Tooltip("The ARCameraManager whose frames carry the light estimate. Empty: the one on this GameObject (the AR camera).")]
        ARCameraManager _cameraManager = null;

        [SerializeField, Tooltip("The light the estimate drives: the scene's Directional Light, URP's main light (the water's glint and the caustics follow it). Empty: the sun of the Lighting settings.")]
        Light _targetLight = null;

        [Header("What follows the estimate")]
        [SerializeField, Tooltip("Turn the light to the estimated main light direction (Main Light Direction).")]
        bool _applyDirection = true;

        [SerializeField, Tooltip("Set the light's intensity from the estimated main light intensity, else from the camera image's average brightness.")]
        bool _applyIntensity = true;

        [SerializeField, Tooltip("Set the light's colour from the estimated main light colour, else from the colour correction (and its colour temperature where the device estimates one).")]
        bool _applyColor = true;

        [SerializeField, Tooltip("Set the scene's ambient light (RenderSettings.ambientProbe) from the estimated spherical harmonics.")]
        bool _applyAmbientProbe = true;

        [Header("Mapping")]
        [SerializeField, Min(0f), Tooltip("Multiplies the estimated intensity: 1 gives the main light's brightness (0 to 1) as the light's intensity, and a camera image exposed to middle grey intensity 1.")]
        float _intensityMultiplier = 1f;

        [SerializeField, Min(0f), Tooltip("Seconds the light takes to cover about two thirds of the way to a new estimate (exponential smoothing; 0 = none). Estimates are noisy from frame to frame.")]
        float _smoothingTime = 0.3f;

        /// <summary>
        /// The ARCameraManager whose frames carry the light estimate. Empty: the one on this GameObject (the AR
        /// camera).
        /// </summary>
        public ARCameraManager cameraManager
        {
            get => _cameraManager;
            set
            {
                if (_cameraManager == value) return;
                Unbind();
                _cameraManager = value;
                Bind();
            }
        }

        /// <summary>
        /// The light the estimate drives: the scene's Directional Light, URP's main light (the water's glint and the
        /// caustics follow it). Empty: the sun of the Lighting settings.
        /// </summary>
        public Light targetLight
        {
            get => _targetLight;
            set
            {
                if (_targetLight == value) return;
                Unbind();
                _targetLight = value;
                Bind();
            }
        }

        /// <summary>Turn the light to the estimated main light direction (Main Light Direction).</summary>
        public bool applyDirection { get => _applyDirection; set => _applyDirection = value; }
        /// <summary>
        /// Set the light's intensity from the estimated main light intensity, else from the camera image's average
        /// brightness.
        /// </summary>
        public bool applyIntensity { get => _applyIntensity; set => _applyIntensity = value; }
        /// <summary>
        /// Set the light's colour from the estimated main light colour, else from the colour correction (and its colour
        /// temperature where the device estimates one).
        /// </summary>
        public bool applyColor { get => _applyColor; set => _applyColor = value; }
        /// <summary>
        /// Set the scene's ambient light (RenderSettings.ambientProbe) from the estimated spherical harmonics.
        /// </summary>
        public bool applyAmbientProbe { get => _applyAmbientProbe; set => _applyAmbientProbe = value; }

        /// <summary>
        /// Multiplies the estimated intensity: 1 gives the main light's brightness (0 to 1) as the light's intensity,
        /// and a camera image exposed to middle grey intensity 1.
        /// </summary>
        public float intensityMultiplier
        {
            get => _intensityMultiplier;
            set => _intensityMultiplier = Mathf.Max(0f, value);
        }

        /// <summary>
        /// Seconds the light takes to cover about two thirds of the way to a new estimate (exponential smoothing; 0 =
        /// none). Estimates are noisy from frame to frame.
        /// </summary>
        public float smoothingTime
        {
            get => _smoothingTime;
            set => _smoothingTime = Mathf.Max(0f, value);
        }
    }
}
