using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class CausticsPlane
    {
        [SerializeField, Tooltip("The water above. Empty: the WaterSurface on a parent.")]
        WaterSurface _water = null;

        [SerializeField, Tooltip("The caustics material (a Sailing+/AR Water/Caustics material). Empty: the MeshRenderer's material. The component renders with its own copy.")]
        Material _material = null;

        [SerializeField, Min(0f), Tooltip("Water depth the sun-map mode pretends, world units (_CausticsDepth): deeper water spreads the sun's image wider, so the lit cells get thinner. The quad itself lies just under the surface, on the real ground the water stands on.")]
        float _depth = 0.2f;

        /// <summary>The water above. Empty: the WaterSurface on a parent.</summary>
        public WaterSurface water
        {
            get => _water;
            set { _water = value; _dirty = true; }
        }

        /// <summary>
        /// The caustics material (a Sailing+/AR Water/Caustics material). Empty: the MeshRenderer's material. The
        /// component renders with its own copy.
        /// </summary>
        public Material material
        {
            get => _material;
            set { _material = value; _dirty = true; }
        }

        /// <summary>
        /// Water depth the sun-map mode pretends, world units (_CausticsDepth): deeper water spreads the sun's image
        /// wider, so the lit cells get thinner. The quad itself lies just under the surface, on the real ground the
        /// water stands on.
        /// </summary>
        public float depth
        {
            get => _depth;
            set => _depth = Mathf.Max(0f, value);
        }

#if UNITY_EDITOR
        void OnValidate() => _dirty = true;
#endif
    }
}
