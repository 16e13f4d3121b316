using UnityEngine;

namespace SailingPlus.ARWater.AR
{
    public sealed partial class ARCameraFeed
    {
        [SerializeField, Range(0.1f, 1f), Tooltip("Size of the copy per axis, relative to the camera. It is only refracted and reflected (blurred by the water), so half size is plenty.")]
        float _scale = 0.5f;

        /// <summary>
        /// Size of the copy per axis, relative to the camera. It is only refracted and reflected (blurred by the
        /// water), so half size is plenty.
        /// </summary>
        public float scale
        {
            get => _scale;
            set => _scale = Mathf.Clamp(value, 0.1f, 1f);
        }
    }
}
