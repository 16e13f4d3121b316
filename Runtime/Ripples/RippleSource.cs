using System.Collections.Generic;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Something that makes waves where it meets the water (the sample's boats): every WaterRipples near it pushes the
    // surface down under it in proportion to how far it moved this frame (its speed times the frame time), so a
    // moving boat leaves a wake and a still one none. Only its position counts; it needs no collider or rigidbody.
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

        // The world point that touches the water.
        public Vector3 contactPoint => transform.TransformPoint(_contactOffset);

        // How far the contact point moved over the last frame, world units (0 on its first frame and after a teleport
        // of more than teleportDistance).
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
