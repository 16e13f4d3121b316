using UnityEngine;

namespace SailingPlus.ARWater
{
    public sealed partial class RippleSource
    {
        [SerializeField, Tooltip("The point that touches the water, in this object's local space (a boat: the middle of its hull at the waterline).")]
        Vector3 _contactOffset = Vector3.zero;

        [SerializeField, Min(0.001f), Tooltip("Radius of the disturbed patch, world units (about the hull's half width).")]
        float _radius = 0.03f;

        [SerializeField, Min(0f), Tooltip("Depth pushed into the surface per metre travelled, millimetres: the wake's strength.")]
        float _strength = 40f;

        [SerializeField, Min(0f), Tooltip("How far above or below the water's plane the contact point still touches it, world units.")]
        float _contactHeight = 0.05f;

        [SerializeField, Min(0f), Tooltip("A move longer than this in one frame is a teleport (the boat was placed anew): no wave.")]
        float _teleportDistance = 0.25f;

        /// <summary>
        /// The point that touches the water, in this object's local space (a boat: the middle of its hull at the
        /// waterline).
        /// </summary>
        public Vector3 contactOffset
        {
            get => _contactOffset;
            set => _contactOffset = Finite.Or(value, Vector3.zero);
        }

        /// <summary>Radius of the disturbed patch, world units (about the hull's half width).</summary>
        public float radius
        {
            get => _radius;
            set => _radius = Mathf.Max(0.001f, Finite.Or(value, 0.03f));
        }

        /// <summary>Depth pushed into the surface per metre travelled, millimetres: the wake's strength.</summary>
        public float strength
        {
            get => _strength;
            set => _strength = Mathf.Max(0f, Finite.Or(value, 0f));
        }

        /// <summary>How far above or below the water's plane the contact point still touches it, world units.</summary>
        public float contactHeight
        {
            get => _contactHeight;
            set => _contactHeight = Mathf.Max(0f, Finite.Or(value, 0f));
        }

        /// <summary>A move longer than this in one frame is a teleport (the boat was placed anew): no wave.</summary>
        public float teleportDistance
        {
            get => _teleportDistance;
            set => _teleportDistance = Mathf.Max(0f, Finite.Or(value, 0f));
        }

#if UNITY_EDITOR
        void OnValidate()
        {
            _radius = Mathf.Max(0.001f, _radius);
            _strength = Mathf.Max(0f, _strength);
        }
#endif
    }
}
