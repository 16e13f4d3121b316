using System;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    /// <summary>
    /// Makes the scene's directional light and ambient probe follow AR Foundation's light estimate where the device has
    /// one, and leaves them as authored where it has none.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Sailing+/AR Water/AR Light Estimation")]
    public sealed partial class ARLightEstimation : MonoBehaviour
    {
        /// <summary>
        /// What keeps the estimate from reaching the light (<see cref="LightEstimationProblems.None"/> when nothing
        /// does).
        /// </summary>
        public LightEstimationProblems problems => _problems;

        /// <summary>The ARCameraManager in use (the assigned one, else this GameObject's).</summary>
        public ARCameraManager boundCameraManager => _manager;

        /// <summary>The light in use (the assigned one, else the sun).</summary>
        public Light boundLight => _light;

        /// <summary>The smoothed estimate being applied.</summary>
        public LightEstimate estimate => _current;

        /// <summary>The fields the last frame provided.</summary>
        public LightEstimateFields lastFrameFields => _lastFrameFields;

        /// <summary>The camera frames received since the component was enabled.</summary>
        public int framesReceived => _frames;

        ARCameraManager _manager;
        Light _light;
        Action<ARCameraFrameEventArgs> _onFrameReceived;
        bool _bound;

        LightEstimate _target;
        LightEstimate _current;
        LightEstimateFields _lastFrameFields;
        int _frames;

        LightSettings _original;
        LightEstimateFields _applied;
        bool _probeApplied;
        AmbientMode _originalAmbientMode;
        SphericalHarmonicsL2 _originalProbe;
        SphericalHarmonicsL2 _writtenProbe;

        LightEstimationProblems _problems;
        ProblemReport _report;

        void OnEnable() => Bind();

        void OnDisable()
        {
            Unbind();
            _report.Reset();
        }

        void Bind()
        {
            if (_bound || !isActiveAndEnabled) return;
            _manager = _cameraManager != null ? _cameraManager : GetComponent<ARCameraManager>();
            _light = _targetLight != null ? _targetLight : RenderSettings.sun;
            _onFrameReceived ??= OnFrameReceived;
            if (_manager != null) _manager.frameReceived += _onFrameReceived;
            if (_light != null) _original = Read(_light);
            _target = default;
            _current = default;
            _lastFrameFields = LightEstimateFields.None;
            _frames = 0;
            _applied = LightEstimateFields.None;
            _probeApplied = false;
            _bound = true;
        }

        void Unbind()
        {
            if (!_bound) return;
            if (_manager != null) _manager.frameReceived -= _onFrameReceived;
            Release(_applied);
            ReleaseProbe();
            _manager = null;
            _light = null;
            _bound = false;
        }

        void OnFrameReceived(ARCameraFrameEventArgs args)
        {
            _frames++;
            _lastFrameFields = EstimatedLight.Merge(ref _target, args.lightEstimation, _intensityMultiplier);
        }

        void Update()
        {
            bool hasLight = _light != null;
            LightEstimation requested = _manager != null ? _manager.requestedLightEstimation : LightEstimation.None;
            LightEstimation current = _manager != null ? _manager.currentLightEstimation : LightEstimation.None;
            _problems = LightEstimationRules.Check(_manager != null, requested, current, ARSession.state, _frames,
                hasLight, hasLight && _light.type == LightType.Directional);
            if (_report.Changed((int)_problems))
                _report.Report((int)_problems, LightEstimationRules.Describe(_problems, requested, current), this, LightEstimationRules.IsWarning(_problems));

            _current = EstimatedLight.Step(_current, _target, EstimatedLight.SmoothingFactor(Time.deltaTime, _smoothingTime));
            LightEstimateFields wanted = _current.fields & EstimatedLight.Enabled(_applyDirection, _applyIntensity, _applyColor, _applyAmbientProbe);

            // A part switched off while running gets its authored value back.
            Release(_applied & ~wanted);
            if (hasLight)
            {
                LightEstimateFields lightFields = wanted & ~LightEstimateFields.AmbientProbe;
                Write(_light, EstimatedLight.Apply(_original, _current), lightFields);
                _applied = (_applied & ~LightEstimateFields.AmbientProbe) | lightFields;
            }
            if ((wanted & LightEstimateFields.AmbientProbe) != 0) WriteProbe(_current.ambientProbe);
            else ReleaseProbe();
        }

        static LightSettings Read(Light light) => new LightSettings
        {
            rotation = light.transform.rotation,
            color = light.color,
            intensity = light.intensity,
            useColorTemperature = light.useColorTemperature,
            colorTemperature = light.colorTemperature,
        };

        static void Write(Light light, LightSettings s, LightEstimateFields fields)
        {
            if ((fields & LightEstimateFields.Direction) != 0) light.transform.rotation = s.rotation;
            if ((fields & LightEstimateFields.Color) != 0) light.color = s.color;
            if ((fields & LightEstimateFields.Intensity) != 0) light.intensity = s.intensity;
            if ((fields & LightEstimateFields.ColorTemperature) != 0)
            {
                light.useColorTemperature = s.useColorTemperature;
                light.colorTemperature = s.colorTemperature;
            }
        }

        // Puts the authored values of these light fields back.
        void Release(LightEstimateFields fields)
        {
            fields &= ~LightEstimateFields.AmbientProbe;
            if (fields == LightEstimateFields.None) return;
            if (_light != null) Write(_light, _original, fields);
            _applied &= ~fields;
        }

        void WriteProbe(SphericalHarmonicsL2 probe)
        {
            if (!_probeApplied)
            {
                _originalAmbientMode = RenderSettings.ambientMode;
                _originalProbe = RenderSettings.ambientProbe;
                // As AR Foundation's HDR sample: the probe is the skybox mode's ambient, which a script may replace.
                RenderSettings.ambientMode = AmbientMode.Skybox;
                _probeApplied = true;
            }
            else if (probe == _writtenProbe)
            {
                return;
            }
            RenderSettings.ambientProbe = probe;
            _writtenProbe = probe;
        }

        void ReleaseProbe()
        {
            if (!_probeApplied) return;
            RenderSettings.ambientMode = _originalAmbientMode;
            RenderSettings.ambientProbe = _originalProbe;
            _probeApplied = false;
        }
    }
}
