using System.Collections.Generic;
using UnityEngine;

namespace SailingPlus.ARWater
{
    /// <summary>
    /// Makes waves where this transform meets the water, in proportion to how far it moved this frame: a moving boat
    /// leaves a wake, a still one none.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Sailing+/AR Water/Ripple Source")]
    public sealed partial class RippleSource : MonoBehaviour
    {
        // Every enabled source, for WaterRipples to gather without a search or an allocation per frame.
        internal static readonly List<RippleSource> active = new List<RippleSource>();

        // Play Mode entered without a domain reload keeps statics.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics() => active.Clear();

        Vector3 _lastPosition;
        bool _hasLastPosition;
        float _travelled;

        /// <summary>The world point that touches the water.</summary>
        public Vector3 contactPoint => transform.TransformPoint(_contactOffset);

        /// <summary>
        /// How far the contact point moved over the last frame, world units (0 on its first frame and after a teleport
        /// of more than teleportDistance).
        /// </summary>
        public float travelled => _travelled;

        void OnEnable()
        {
            active.Add(this);
            _hasLastPosition = false;
            _travelled = 0f;
        }

        void OnDisable()
        {
            active.Remove(this);
            _hasLastPosition = false;
            _travelled = 0f;
        }

        void Update()
        {
            Vector3 position = contactPoint;
            _travelled = _hasLastPosition ? RippleSources.Travelled(_lastPosition, position, _teleportDistance) : 0f;
            _lastPosition = position;
            _hasLastPosition = true;
        }
    }
}
