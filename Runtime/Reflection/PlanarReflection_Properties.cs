using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class PlanarReflection
    {
        #region Reflection camera

        [Header("Reflection camera")]
        [SerializeField, Tooltip("Layers the reflection draws (the boats). The water's own layer is always left out; the background plane's layer is always added.")]
        LayerMask _reflectedLayers = ~0;

        [SerializeField, Tooltip("Index in the URP asset's renderer list of a lean renderer for the reflection (no AR background, SSAO or other features). -1: the default renderer.")]
        int _rendererIndex = -1;

        [SerializeField, Range(0.1f, 1f), Tooltip("Reflection texture size per axis, relative to the camera. 0.5 = half width and half height (a quarter of the pixels, the paper's choice). Medium quality caps it at 0.5.")]
        float _textureScale = 0.5f;

        [SerializeField, Tooltip("Render the reflection into R11G11B10 float where the device supports it (else 8-bit RGBA). Off by default: R11G11B10 has no alpha, so texels nothing was mirrored into reflect black instead of showing what is behind the water.")]
        bool _allowHdr = false;

        [SerializeField, Min(0f), Tooltip("Moves the clip plane this far above the water (world units), so nothing right at the waterline leaks into the reflection.")]
        float _clipPlaneOffset = 0.01f;

        [SerializeField, Tooltip("Also reflect for the Editor's Scene view.")]
        bool _reflectInSceneView = true;

        /// <summary>
        /// Layers the reflection draws (the boats). The water's own layer is always left out; the background plane's
        /// layer is always added.
        /// </summary>
        public LayerMask reflectedLayers
        {
            get => _reflectedLayers;
            set => _reflectedLayers = value;
        }

        /// <summary>
        /// Index in the URP asset's renderer list of a lean renderer for the reflection (no AR background, SSAO or
        /// other features). -1: the default renderer.
        /// </summary>
        public int rendererIndex
        {
            get => _rendererIndex;
            set { _rendererIndex = value; _rendererDirty = true; }
        }

        /// <summary>
        /// Reflection texture size per axis, relative to the camera. 0.5 = half width and half height (a quarter of the
        /// pixels, the paper's choice). Medium quality caps it at 0.5.
        /// </summary>
        public float textureScale
        {
            get => _textureScale;
            set => _textureScale = Mathf.Clamp(value, 0.1f, 1f);
        }

        /// <summary>
        /// Render the reflection into R11G11B10 float where the device supports it (else 8-bit RGBA). Off by default:
        /// R11G11B10 has no alpha, so texels nothing was mirrored into reflect black instead of showing what is behind
        /// the water.
        /// </summary>
        public bool allowHdr
        {
            get => _allowHdr;
            set { _allowHdr = value; _formatDirty = true; }
        }

        /// <summary>
        /// Moves the clip plane this far above the water (world units), so nothing right at the waterline leaks into
        /// the reflection.
        /// </summary>
        public float clipPlaneOffset
        {
            get => _clipPlaneOffset;
            set => _clipPlaneOffset = Mathf.Max(0f, value);
        }

        /// <summary>Also reflect for the Editor's Scene view.</summary>
        public bool reflectInSceneView
        {
            get => _reflectInSceneView;
            set => _reflectInSceneView = value;
        }

        #endregion

        #region Background (the camera image around the water)

        [Header("Background (the camera image around the water)")]
        [SerializeField, Min(0f), Tooltip("Radius of the circle the background plane moves on, world units. Never less than half the water's diagonal (paper, Figure 11).")]
        float _backgroundRadius = 2f;

        [SerializeField, Tooltip("Height of the background plane's centre above the water, world units.")]
        float _backgroundHeight = 0.5f;

        /// <summary>
        /// Radius of the circle the background plane moves on, world units. Never less than half the water's diagonal
        /// (paper, Figure 11).
        /// </summary>
        public float backgroundRadius
        {
            get => _backgroundRadius;
            set => _backgroundRadius = Mathf.Max(0f, value);
        }

        /// <summary>Height of the background plane's centre above the water, world units.</summary>
        public float backgroundHeight
        {
            get => _backgroundHeight;
            set => _backgroundHeight = value;
        }

        #endregion

        #region Editor change validation

#if UNITY_EDITOR
        void OnValidate()
        {
            _rendererDirty = true;
            _formatDirty = true;
        }
#endif

        #endregion
    }
}
