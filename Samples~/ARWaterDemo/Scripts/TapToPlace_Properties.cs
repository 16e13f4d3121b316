using System;
using UnityEngine;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    public sealed partial class TapToPlace
    {
        [SerializeField, Tooltip("The AR Raycast Manager on the XR Origin.")]
        ARRaycastManager _raycastManager = default;

        [SerializeField, Tooltip("Optional: the AR Plane Manager, to tell the user when no surface has been found yet.")]
        ARPlaneManager _planeManager = default;

        [SerializeField, Tooltip("Optional: the AR Anchor Manager; the target is then parented to an anchor on the tapped plane, so it stays put as tracking refines the plane.")]
        ARAnchorManager _anchorManager = default;

        [SerializeField, Tooltip("The object a tap moves onto the tapped surface.")]
        Transform _target = default;

        [SerializeField, Tooltip("Keep the target inactive until the first tap places it.")]
        bool _hideUntilPlaced = true;

        [SerializeField, Range(0f, 45f), Tooltip("How far, in degrees, a surface may tilt and still count as horizontal.")]
        float _maxTiltDegrees = 10f;

        [SerializeField, Tooltip("Show what to do next at the bottom of the screen.")]
        bool _showHints = true;

        [SerializeField, Tooltip("Optional: taps on this panel's buttons do not move the target.")]
        WaterEffectsPanel _panel = default;

        [SerializeField, Tooltip("Hide the AR Plane Manager's planes once the target is placed (shown again to place it again).")]
        bool _hidePlanesWhenPlaced = true;

        [SerializeField, Range(0.3f, 2f), Tooltip("Seconds a finger held still takes to ask for placing the target again.")]
        float _replaceHoldSeconds = 0.6f;

        public ARRaycastManager raycastManager { get => _raycastManager; set => _raycastManager = value; }
        public ARPlaneManager planeManager { get => _planeManager; set => _planeManager = value; }
        public ARAnchorManager anchorManager { get => _anchorManager; set => _anchorManager = value; }
        public Transform target { get => _target; set => _target = value; }
        public bool hideUntilPlaced { get => _hideUntilPlaced; set => _hideUntilPlaced = value; }
        public float maxTiltDegrees { get => _maxTiltDegrees; set => _maxTiltDegrees = value; }
        public bool showHints { get => _showHints; set => _showHints = value; }
        public WaterEffectsPanel panel { get => _panel; set => _panel = value; }
        public bool hidePlanesWhenPlaced { get => _hidePlanesWhenPlaced; set => _hidePlanesWhenPlaced = value; }
        public float replaceHoldSeconds { get => _replaceHoldSeconds; set => _replaceHoldSeconds = value; }

        // True once a tap has put the target on a surface.
        public bool isPlaced => _placed;

        // The anchor the target is parented to (null without an anchor manager, or where the provider made none).
        public ARAnchor anchor => _anchor;

        // True between PlaceAgain (a touch held still) and the tap that places the target again.
        public bool isPlacingAgain => _placingAgain;

        // What the user should do next (null when there is nothing to say). Constant strings: reading it
        // every frame does not allocate.
        public string hint => _hint;

        // Raised with the world pose the target was moved to.
        public event Action<Pose> placed;
    }
}
