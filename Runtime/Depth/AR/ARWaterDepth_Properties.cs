using UnityEngine;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.AR
{
    public sealed partial class ARWaterDepth
    {
        [SerializeField, Tooltip("The AROcclusionManager that requests the phone's depth (Environment Depth Mode Fastest or Medium, Occlusion Preference Mode Prefer Environment Occlusion). Empty: the one on this GameObject (the AR camera).")]
        AROcclusionManager _occlusionManager = null;

        /// <summary>
        /// The AROcclusionManager that requests the phone's depth (Environment Depth Mode Fastest or Medium, Occlusion
        /// Preference Mode Prefer Environment Occlusion). Empty: the one on this GameObject (the AR camera).
        /// </summary>
        public AROcclusionManager occlusionManager
        {
            get => _occlusionManager;
            set
            {
                _occlusionManager = value;
                if (isActiveAndEnabled) Bind();
            }
        }
    }
}
