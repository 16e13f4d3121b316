using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class WaterRipples
    {
        [SerializeField, Tooltip("The simulation shader, the package's Shaders/WaterRipples.shader (Hidden/Sailing+/AR Water/Ripples). A reference, so that player builds keep it; nothing looks it up by name.")]
        Shader _shader = null;

        [SerializeField, Min(MinimumCellSize), Tooltip("Simulation cell, world units: 1/256 gives a 256 x 256 texture over a 1 m water. The grid has 8 to 1024 cells per side; the cells grow past that.")]
        float _cellSize = 1f / 256f;

        [SerializeField, Min(0f), Tooltip("Speed of the waves, m/s. Clamped to the grid's stability limit c dt sqrt(1/dx^2 + 1/dz^2) <= 0.99 (square cells: c dt / dx <= 0.7, under 1/sqrt 2): see Effective Wave Speed.")]
        float _waveSpeed = 0.25f;

        [SerializeField, Min(0f), Tooltip("How fast the waves die away, 1/s (0: never, they only lose energy at the edges).")]
        float _damping = 0.6f;

        [SerializeField, Range(0f, RippleSimulation.MaximumEdgeLoss), Tooltip("What the water's edge takes from a wave it reflects: 0 reflects it whole, 1 absorbs as much as one cell can.")]
        float _edgeLoss = 0.3f;

        [SerializeField, Range(MinimumRate, MaximumRate), Tooltip("Fixed simulation steps per second, whatever the frame rate (the same surface at 30 and 60 fps).")]
        int _simulationRate = 60;

        [SerializeField, Range(1, MaximumSubSteps), Tooltip("Wave-equation steps per simulation step: more let faster waves stay stable (the limit grows with them), at one pass each.")]
        int _subSteps = 2;

        [SerializeField, Min(0f), Tooltip("How much the ripples tilt the water's normal: 1 is the true slope of the simulated surface; the default 15 steepens them: the grid's waves are centimetres long and millimetres high, and would barely tilt the light.")]
        float _strength = 15f;

        [SerializeField, Min(0.001f), Tooltip("Radius of the ring a tap drops (Drop without a radius), world units.")]
        float _dropRadius = 0.02f;

        /// <summary>The smallest <see cref="cellSize"/>, world units.</summary>
        public const float MinimumCellSize = 0.0005f;
        /// <summary>The lowest <see cref="simulationRate"/>, steps a second.</summary>
        public const int MinimumRate = 10;
        /// <summary>The highest <see cref="simulationRate"/>, steps a second.</summary>
        public const int MaximumRate = 240;
        /// <summary>The most <see cref="subSteps"/>.</summary>
        public const int MaximumSubSteps = 8;

        /// <summary>
        /// The simulation shader, the package's Shaders/WaterRipples.shader (Hidden/Sailing+/AR Water/Ripples). A
        /// reference, so that player builds keep it; nothing looks it up by name.
        /// </summary>
        public Shader shader
        {
            get => _shader;
            set { _shader = value; _dirty = true; }
        }

        /// <summary>
        /// Simulation cell, world units: 1/256 gives a 256 x 256 texture over a 1 m water. The grid has 8 to 1024 cells
        /// per side; the cells grow past that.
        /// </summary>
        public float cellSize
        {
            get => _cellSize;
            set { _cellSize = Mathf.Max(MinimumCellSize, Finite.Or(value, 1f / 256f)); _dirty = true; }
        }

        /// <summary>
        /// Speed of the waves, m/s. Clamped to the grid's stability limit c dt sqrt(1/dx^2 + 1/dz^2) &lt;= 0.99 (square
        /// cells: c dt / dx &lt;= 0.7, under 1/sqrt 2): see Effective Wave Speed.
        /// </summary>
        public float waveSpeed
        {
            get => _waveSpeed;
            set => _waveSpeed = Mathf.Max(0f, Finite.Or(value, 0f));
        }

        /// <summary>How fast the waves die away, 1/s (0: never, they only lose energy at the edges).</summary>
        public float damping
        {
            get => _damping;
            set => _damping = Mathf.Max(0f, Finite.Or(value, 0f));
        }

        /// <summary>
        /// What the water's edge takes from a wave it reflects: 0 reflects it whole, 1 absorbs as much as one cell can.
        /// </summary>
        public float edgeLoss
        {
            get => _edgeLoss;
            set => _edgeLoss = Mathf.Clamp(Finite.Or(value, 0f), 0f, RippleSimulation.MaximumEdgeLoss);
        }

        /// <summary>
        /// Fixed simulation steps per second, whatever the frame rate (the same surface at 30 and 60 fps).
        /// </summary>
        public int simulationRate
        {
            get => _simulationRate;
            set { _simulationRate = Mathf.Clamp(value, MinimumRate, MaximumRate); _dirty = true; }
        }

        /// <summary>
        /// Wave-equation steps per simulation step: more let faster waves stay stable (the limit grows with them), at
        /// one pass each.
        /// </summary>
        public int subSteps
        {
            get => _subSteps;
            set => _subSteps = Mathf.Clamp(value, 1, MaximumSubSteps);
        }

        /// <summary>
        /// How much the ripples tilt the water's normal: 1 is the true slope of the simulated surface; the default 15
        /// steepens them: the grid's waves are centimetres long and millimetres high, and would barely tilt the light.
        /// </summary>
        public float strength
        {
            get => _strength;
            set => _strength = Mathf.Max(0f, Finite.Or(value, 0f));
        }

        /// <summary>Radius of the ring a tap drops (Drop without a radius), world units.</summary>
        public float dropRadius
        {
            get => _dropRadius;
            set => _dropRadius = Mathf.Max(0.001f, Finite.Or(value, 0.02f));
        }

#if UNITY_EDITOR
        void OnValidate() => _dirty = true;
#endif
    }
}
