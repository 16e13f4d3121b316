using UnityEngine;

namespace SailingPlus.ARWater.AR
{
    public sealed partial class BackgroundPlane
    {
        [Header("Links")]
        [SerializeField, Tooltip("The reflection that draws this plane. Empty: the PlanarReflection on a parent.")]
        PlanarReflection _reflection = null;

        [SerializeField, Tooltip("The AR camera, whose culling mask leaves this plane's layer out. Empty: the XR Origin's camera, else the camera tagged MainCamera.")]
        Camera _mainCamera = null;

        [Header("Plane")]
        [SerializeField, Min(0.01f), Tooltip("Smallest width and height of the plane, world units. It grows to cover what the reflection camera sees of it, pitch included.")]
        float _minimumSize = 1f;

        [SerializeField, Tooltip("Take this plane's layer out of the main camera's culling mask while enabled (and put it back after).")]
        bool _manageMainCameraMask = true;

        /// <summary>The reflection that draws this plane. Empty: the PlanarReflection on a parent.</summary>
        public PlanarReflection reflection
        {
            get => _reflection;
            set { _reflection = value; _dirty = true; }
        }

        /// <summary>
        /// The AR camera, whose culling mask leaves this plane's layer out. Empty: the XR Origin's camera, else the
        /// camera tagged MainCamera.
        /// </summary>
        public Camera mainCamera
        {
            get => _mainCamera;
            set { _mainCamera = value; _dirty = true; }
        }

        /// <summary>
        /// Smallest width and height of the plane, world units. It grows to cover what the reflection camera sees of
        /// it, pitch included.
        /// </summary>
        public float minimumSize
        {
            get => _minimumSize;
            set
            {
                _minimumSize = Mathf.Max(0.01f, value);
                PublishMinimumSize();
            }
        }

        /// <summary>
        /// Take this plane's layer out of the main camera's culling mask while enabled (and put it back after).
        /// </summary>
        public bool manageMainCameraMask
        {
            get => _manageMainCameraMask;
            set { _manageMainCameraMask = value; _dirty = true; }
        }

#if UNITY_EDITOR
        void OnValidate() => _dirty = true;
#endif
    }
}
