using System;
using UnityEngine;
using UnityEngine.Experimental.Rendering;
using UnityEngine.Rendering;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// Waves on the water: boats (<see cref="RippleSource"/>) and drops (<see cref="Drop"/>) make ripples that spread,
    /// reflect at the water's edges and die away, whatever the frame rate.
    /// </summary>
    [DisallowMultipleComponent]
    [RequireComponent(typeof(WaterSurface))]
    [AddComponentMenu("Sailing+/AR Water/Water Ripples")]
    public sealed partial class WaterRipples : MonoBehaviour
    {
        #region Public state

        /// <summary>
        /// The state the water samples (r height now, g a step ago, millimetres; ba its slope), null while off.
        /// </summary>
        public RenderTexture texture => _running ? _state[_current] : null;

        /// <summary>Whether the simulation runs (a shader, a supported format, a ready water).</summary>
        public bool isRunning => _running;

        /// <summary>The simulation texture's size in cells.</summary>
        public Vector2Int resolution => _resolution;

        /// <summary>The simulation texture's format on this device (a half-float RGBA format).</summary>
        public GraphicsFormat textureFormat => _format;

        /// <summary>
        /// The coefficients of the last step, after the stability clamp (effective wave speed included).
        /// </summary>
        public RippleCoefficients coefficients => _coefficients;

        /// <summary>Simulation steps run (or skipped after a hitch) since the simulation (re)started.</summary>
        public long stepCount => _stepsDone;

        /// <summary>Sources and drops waiting for the next Sources pass.</summary>
        public int pendingSources => _pendingCount;

        /// <summary>
        /// Up to this many sources enter one Sources pass (the shader's ARWATER_RIPPLE_SOURCES_PER_PASS); more wait for
        /// the next frame's.
        /// </summary>
        public const int SourcesPerPass = 16;

        /// <summary>Drops and sources waiting at most; beyond, Drop returns false.</summary>
        public const int MaximumPending = 256;

        /// <summary>Steps run in one frame at most: after a longer hitch the backlog is skipped.</summary>
        public const int MaximumStepsPerFrame = 8;

        /// <summary>Drops a ring on the water at the next simulation step (the sample's tap).</summary>
        /// <param name="worldPoint">Where, on the water.</param>
        /// <param name="height">How far the surface is raised, millimetres.</param>
        /// <param name="radius">The ring's radius, world units; 0: the Drop Radius.</param>
        /// <returns>False, with nothing queued, while the ripples are off, off the water, or when <see cref="MaximumPending"/> drops wait.</returns>
        public bool Drop(Vector3 worldPoint, float height, float radius = 0f)
        {
            if (!_running || _water == null) return false;
            float r = radius > 0f && Finite.Is(radius) ? radius : _dropRadius;
            if (!RippleSources.TryCell(worldPoint, _water.center, _water.transform.right, _water.transform.forward, _water.up,
                    _water.worldSize, _resolution, Mathf.Max(r, 0.05f), 0f, out Vector2 cell)) return false;
            return Enqueue(RippleSources.Source(cell, r, _cellWorld, height));
        }

        #endregion

        #region Private state

        WaterSurface _water;
        readonly RenderTexture[] _state = new RenderTexture[2];
        int _current;
        Material _material;
        CommandBuffer _command;
        Vector2Int _resolution;
        Vector2 _cellWorld;
        GraphicsFormat _format;
        RippleCoefficients _coefficients;
        bool _running;
        bool _dirty = true;
        bool _clockStarted;
        double _startTime;
        long _stepsDone;
        readonly Vector4[] _pending = new Vector4[MaximumPending];
        int _pendingCount;
        readonly Vector4[] _batch = new Vector4[SourcesPerPass];
        ProblemReport _report;
        Action<WaterSurface> _onFlowUpdated;

        #endregion

        #region MonoBehaviour implementation

        void OnEnable()
        {
            _water = GetComponent<WaterSurface>();
            _onFlowUpdated ??= OnFlowUpdated;
            _water.flowUpdated += _onFlowUpdated;
            _dirty = true;
        }

        void OnDisable()
        {
            if (_water != null)
            {
                _water.flowUpdated -= _onFlowUpdated;
                Material water = _water.runtimeMaterial;
                if (water != null)
                {
                    RipplesKeywords.ApplyTo(water, false);
                    water.SetTexture(ShaderIDs.RippleTex, Texture2D.blackTexture);
                }
            }
            ReleaseTextures();
            ObjectUtility.Destroy(_material);
            _material = null;
            _command?.Release();
            _command = null;
            _running = false;
            _pendingCount = 0;
            _clockStarted = false;
            _stepsDone = 0;
            _format = GraphicsFormat.None;
            _report.Reset();
        }

        #endregion

        #region Simulation

        void OnFlowUpdated(WaterSurface water)
        {
            Material target = water.runtimeMaterial;
            _running = Prepare(water);
            if (!_running)
            {
                if (target != null) RipplesKeywords.ApplyTo(target, false);
                return;
            }
            GatherSources(water);
            Simulate();
            target.SetTexture(ShaderIDs.RippleTex, _state[_current]);
            RipplesKeywords.ApplyTo(target, RipplesKeywords.Ripples(_running, _state[_current]));
        }

        // The shader, the format and the textures for the water's size; false (reported once) when one is missing.
        bool Prepare(WaterSurface water)
        {
            if (_dirty)
            {
                _dirty = false;
                if (_material != null && _material.shader != _shader)
                {
                    ObjectUtility.Destroy(_material);
                    _material = null;
                }
                _clockStarted = false;
            }
            int problem = 0;
            if (_shader == null) problem = 1;
            else
            {
                if (_format == GraphicsFormat.None)
                    _format = RippleTextureRules.Choose(SystemInfo.IsFormatSupported(RippleTextureRules.Preferred, GraphicsFormatUsage.Render),
                        SystemInfo.IsFormatSupported(RippleTextureRules.Fallback, GraphicsFormatUsage.Render));
                if (_format == GraphicsFormat.None) problem = 2;
            }
            if (_report.Changed(problem))
                _report.Report(problem, problem == 1 ? "No ripple shader: assign the package's Shaders/WaterRipples.shader (the prefab has it). Ripples are off."
                    : problem == 2 ? RippleTextureRules.Unsupported : null, this);
            if (problem != 0)
            {
                ReleaseTextures();
                return false;
            }

            if (_material == null) _material = new Material(_shader) { name = "Sailing+ AR Water Ripples", hideFlags = HideFlags.HideAndDontSave };
            _command ??= new CommandBuffer { name = "Sailing+ AR Water ripples" };

            Vector2 size = water.worldSize;
            Vector2Int resolution = RippleSimulation.Resolution(size, _cellSize);
            if (_state[0] == null || RippleSimulation.NeedsNewGrid(_resolution, resolution))
            {
                ReleaseTextures();
                _resolution = resolution;
                for (int i = 0; i < 2; i++)
                {
                    _state[i] = new RenderTexture(resolution.x, resolution.y, 0, _format)
                    {
                        name = "Sailing+ AR Water Ripples " + i,
                        hideFlags = HideFlags.HideAndDontSave,
                        // The water samples the slope bilinearly; the simulation reads cells with Load, unfiltered.
                        filterMode = FilterMode.Bilinear,
                        wrapMode = TextureWrapMode.Clamp,
                    };
                    _state[i].Create();
                }
                _current = 0;
                // A new grid starts flat (a render texture's first contents are undefined).
                _command.Clear();
                for (int i = 0; i < 2; i++)
                {
                    _command.SetRenderTarget(_state[i]);
                    _command.ClearRenderTarget(false, true, Color.clear);
                }
                Graphics.ExecuteCommandBuffer(_command);
                _clockStarted = false;
            }
            _cellWorld = new Vector2(size.x / _resolution.x, size.y / _resolution.y);
            return true;
        }

        void GatherSources(WaterSurface water)
        {
            Transform t = water.transform;
            Vector3 centre = water.center, right = t.right, forward = t.forward, up = water.up;
            Vector2 size = water.worldSize;
            for (int i = 0; i < RippleSource.active.Count; i++)
            {
                RippleSource source = RippleSource.active[i];
                if (source.travelled <= 0f || source.strength <= 0f) continue;
                if (!RippleSources.TryCell(source.contactPoint, centre, right, forward, up, size, _resolution, source.contactHeight, source.radius, out Vector2 cell)) continue;
                Enqueue(RippleSources.Source(cell, source.radius, _cellWorld, RippleSources.WakeHeight(source.strength, source.travelled)));
            }
        }

        bool Enqueue(Vector4 source)
        {
            if (_pendingCount >= MaximumPending) return false;
            _pending[_pendingCount++] = source;
            return true;
        }

        void Simulate()
        {
            double now = Time.timeAsDouble;
            if (!_clockStarted)
            {
                _clockStarted = true;
                _startTime = now;
                _stepsDone = 0;
            }
            int due = RippleSimulation.DueSteps(now - _startTime, _simulationRate, _stepsDone, MaximumStepsPerFrame, out long skipped);
            _stepsDone += due + skipped;
            if (due == 0) return;

            float stepLength = 1f / (_simulationRate * _subSteps);
            _coefficients = RippleSimulation.Coefficients(_waveSpeed, _damping, _edgeLoss, stepLength, _cellWorld);
            _material.SetVector(ShaderIDs.RippleGrid, new Vector4(_resolution.x, _resolution.y, 0f, 0f));
            _material.SetVector(ShaderIDs.RippleCoefficients, new Vector4(_coefficients.kx, _coefficients.kz, _coefficients.damping, _coefficients.edgeDamping));
            // Heights are millimetres, the slope per metre: a cell difference over 1000 cell widths.
            _material.SetVector(ShaderIDs.RippleSlopeScale, new Vector4(_strength / (1000f * _cellWorld.x), _strength / (1000f * _cellWorld.y), 0f, 0f));

            int batch = Math.Min(_pendingCount, SourcesPerPass);
            if (batch > 0)
            {
                Array.Copy(_pending, _batch, batch);
                for (int i = batch; i < SourcesPerPass; i++) _batch[i] = Vector4.zero;
                Array.Copy(_pending, batch, _pending, 0, _pendingCount - batch);
                _pendingCount -= batch;
                // Unused entries stay zero: a source of height 0 adds nothing.
                _material.SetVectorArray(ShaderIDs.RippleSources, _batch);
            }

            _command.Clear();
            for (int s = 0; s < due; s++)
            {
                // One batch per frame, on its first step: the material holds one source array at a time.
                if (s == 0 && batch > 0) Blit(1);
                for (int sub = 0; sub < _subSteps; sub++) Blit(0);
            }
            Graphics.ExecuteCommandBuffer(_command);
        }

        void Blit(int pass)
        {
            _command.Blit(_state[_current], _state[1 - _current], _material, pass);
            _current = 1 - _current;
        }

        void ReleaseTextures()
        {
            for (int i = 0; i < 2; i++)
            {
                if (_state[i] == null) continue;
                _state[i].Release();
                ObjectUtility.Destroy(_state[i]);
                _state[i] = null;
            }
            _resolution = default;
        }

        #endregion
    }
}
