using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class WaterSurface
    {
        #region Surface

        [Header("Surface")]
        [SerializeField, Tooltip("The water material (a Sailing+/AR Water/Water material). Empty: the MeshRenderer's material. The component renders with its own copy and never changes this asset.")]
        Material _material = null;

        [SerializeField, Tooltip("Width (local X) and length (local Z) of the water, in local units (world units at a scale of 1). The component builds its quad mesh from it.")]
        Vector2 _size = new Vector2(1f, 1f);

        [SerializeField, Tooltip("The package's ARWaterVariants collection (Shaders/). A player build keeps only the effect variants its materials use or a collection it references lists; this keeps every variant the component switches at run time, and warms them up when the water is enabled.")]
        ShaderVariantCollection _shaderVariants = null;

        /// <summary>
        /// The water material (a Sailing+/AR Water/Water material). Empty: the MeshRenderer's material. The component
        /// renders with its own copy and never changes this asset.
        /// </summary>
        public Material material
        {
            get => _material;
            set { _material = value; _dirty = true; }
        }

        /// <summary>
        /// Width (local X) and length (local Z) of the water, in local units (world units at a scale of 1; see
        /// <see cref="WaterSurface.worldSize"/>). The component builds its quad mesh from it.
        /// </summary>
        public Vector2 size
        {
            get => _size;
            set { _size = value; _dirty = true; }
        }

        /// <summary>
        /// The package's ARWaterVariants collection (Shaders/). A player build keeps only the effect variants its
        /// materials use or a collection it references lists; this keeps every variant the component switches at run
        /// time, and warms them up when the water is enabled.
        /// </summary>
        public ShaderVariantCollection shaderVariants
        {
            get => _shaderVariants;
            set => _shaderVariants = value;
        }

        #endregion

        #region Quality and effects

        [Header("Quality and effects")]
        [SerializeField, Tooltip("Low: analytic background reflection, no second camera, no caustics. Medium: planar reflection at up to half width and height, no caustics. High: everything below.")]
        WaterQuality _quality = WaterQuality.High;

        [SerializeField, Tooltip("Flow-map distorted normals. Off: a flat mirror (the paper's base shader).")]
        bool _distortion = true;

        [SerializeField, Tooltip("Screen-space refraction of what is under the water.")]
        bool _refraction = true;

        [SerializeField, Tooltip("Planar: a second camera renders the boats and the background plane mirrored. Analytic: the shader intersects the reflected ray with the background plane.")]
        ReflectionMode _reflection = ReflectionMode.Planar;

        [SerializeField, Tooltip("Caustics: light focused by the ripples, drawn where Caustics Target says.")]
        bool _caustics = true;

        [SerializeField, Tooltip("Water: the water lights what is seen through it (needs refraction; no extra pass). Plane: the paper's CausticsPlane under the water draws them.")]
        CausticsTarget _causticsTarget = CausticsTarget.Water;

        /// <summary>
        /// Low: analytic background reflection, no second camera, no caustics. Medium: planar reflection at up to half
        /// width and height, no caustics. High: everything below.
        /// </summary>
        public WaterQuality quality
        {
            get => _quality;
            set { _quality = value; _dirty = true; }
        }

        /// <summary>Flow-map distorted normals. Off: a flat mirror (the paper's base shader).</summary>
        public bool distortion
        {
            get => _distortion;
            set { _distortion = value; _dirty = true; }
        }

        /// <summary>Screen-space refraction of what is under the water.</summary>
        public bool refraction
        {
            get => _refraction;
            set { _refraction = value; _dirty = true; }
        }

        /// <summary>
        /// Planar: a second camera renders the boats and the background plane mirrored. Analytic: the shader intersects
        /// the reflected ray with the background plane.
        /// </summary>
        public ReflectionMode reflection
        {
            get => _reflection;
            set { _reflection = value; _dirty = true; }
        }

        /// <summary>Caustics: light focused by the ripples, drawn where Caustics Target says.</summary>
        public bool caustics
        {
            get => _caustics;
            set { _caustics = value; _dirty = true; }
        }

        /// <summary>
        /// Water: the water lights what is seen through it (needs refraction; no extra pass). Plane: the paper's
        /// CausticsPlane under the water draws them.
        /// </summary>
        public CausticsTarget causticsTarget
        {
            get => _causticsTarget;
            set { _causticsTarget = value; _dirty = true; }
        }

        /// <summary>The effect toggles as set on the inspector, before the tier and problems cap them.</summary>
        public WaterEffectToggles toggles =>
 new WaterEffectToggles(_distortion, _refraction, _reflection, _caustics);

        #endregion

        #region Editor change validation

#if UNITY_EDITOR
        // A new size reaches the mesh at once (its vertices; assigning a mesh is not allowed in OnValidate).
        void OnValidate()
        {
            _dirty = true;
            if (_mesh != null && _meshSize != _size && WaterValidation.IsValidSize(_size))
            {
                QuadMesh.Apply(_mesh, QuadMesh.Horizontal(_size));
                _meshSize = _size;
            }
        }
#endif

        #endregion
    }
}
