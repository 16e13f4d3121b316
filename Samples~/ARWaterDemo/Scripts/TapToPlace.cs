using System.Collections.Generic;
using UnityEngine;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.XR.ARFoundation;
using UnityEngine.XR.ARSubsystems;
using Touch = UnityEngine.InputSystem.EnhancedTouch.Touch;
using TouchPhase = UnityEngine.InputSystem.TouchPhase;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    // Tap a detected horizontal plane to move the target there. A tap is a touch the Input System recognises
    // as one (short, without moving far) in a gesture that never had a second finger, so ending a pinch
    // does not move the target. Once placed, a tap on the water itself drops a ring where the target has a
    // WaterRipples (WaterRipples.Drop), and a tap beside it moves it. The detected planes (the AR Plane
    // Manager's prefab) show while placing and hide once placed, as AR Foundation's samples hide them (each
    // trackable's GameObject inactive; detection keeps running, so raycasts still hit them); touching and holding
    // shows them again until the next tap places the target. With an AR Anchor Manager the target is parented to an
    // ARAnchor attached to the tapped plane (the previous one removed), so it follows the plane as tracking refines
    // it; the anchor is removed, and the target put back where it was in the hierarchy, when this is disabled.
    public sealed partial class TapToPlace : MonoBehaviour
    {
        const string HintNoRaycastManager = "Tap To Place needs an AR Raycast Manager (on the XR Origin).";
        const string HintNoTarget = "Tap To Place has no target to place.";
        const string HintARNotRunning = "AR is not running. On a phone, ARCore must be enabled in XR Plug-in Management and supported by the device; in the Editor, enable XR Simulation.";
        const string HintHorizontalDetectionOff = "Horizontal plane detection is off on the AR Plane Manager.";
        const string HintNoPlaneYet = "Move the phone slowly over a floor or a table to find a surface.";
        const string HintTapToPlace = "Tap a surface to place the water.";
        const string HintMissed = "No surface there. Tap on a detected surface.";
        const string HintNotHorizontal = "That surface is not level. Tap a floor or a table.";
        const string HintPlaced = "Tap to move the water, pinch to resize it, touch and hold to place it again.";
        const string HintPlaceAgain = "Tap a surface to place the water again.";

        // How far (pixels) a held finger may drift and still count as holding still.
        const float HoldSlop = 12f;

        enum TapResult { None, Missed, NotHorizontal }

        // The ring a tap on the water drops: millimetres at its centre.
        const float TapRingHeight = 4f;

        // Reused for every raycast: Raycast replaces its contents.
        readonly List<ARRaycastHit> _hits = new List<ARRaycastHit>(8);
        int _maxTouchesInGesture;
        bool _placed;
        bool _placingAgain;
        bool _planesShown = true;
        int _heldTouchId = -1;
        float _heldSeconds;
        ARAnchor _anchor;
        Transform _targetParent;
        TapResult _lastTap;
        string _hint;
        GUIStyle _hintStyle;

        void Awake()
        {
            // OnGUI below uses GUI only, never GUILayout: skip the layout pass.
            useGUILayout = false;
            // Where the target goes back to when it leaves its anchor.
            _targetParent = _target != null ? _target.parent : null;
        }

        void OnEnable()
        {
            EnhancedTouchSupport.Enable();
            if (_target != null && _hideUntilPlaced && !_placed) _target.gameObject.SetActive(false);
        }

        void OnDisable()
        {
            // Balances the Enable above; the Input System counts the calls.
            EnhancedTouchSupport.Disable();
            // The planes are the plane manager's: shown again as it made them.
            ShowPlanes(true);
            ReleaseAnchor();
            _heldTouchId = -1;
        }

        void Update()
        {
            _hint = CurrentHint();
            HandleTouches();
            // After the touches: the frame that places the target already draws no planes.
            ShowPlanes(!_hidePlanesWhenPlaced || !_placed || _placingAgain);
        }

        void HandleTouches()
        {
            var touches = Touch.activeTouches;
            if (touches.Count == 0)
            {
                _maxTouchesInGesture = 0;
                return;
            }
            if (touches.Count > _maxTouchesInGesture) _maxTouchesInGesture = touches.Count;
            if (_maxTouchesInGesture != 1) return;

            Touch touch = touches[0];
            // A touch on the effects panel (begun there, or ending there) is not a touch on the scene behind it.
            if (_panel != null && (_panel.Owns(touch.touchId) || _panel.Covers(touch.screenPosition))) return;
            if (touch.inProgress)
            {
                Hold(touch);
                return;
            }
            if (touch.phase != TouchPhase.Ended || !touch.isTap) return;
            TryPlace(touch.screenPosition);
        }

        // A finger held still for replaceHoldSeconds once the target is placed asks to place it again (once per touch).
        void Hold(Touch touch)
        {
            if (touch.touchId != _heldTouchId)
            {
                _heldTouchId = touch.touchId;
                _heldSeconds = 0f;
                return;
            }
            if (_heldSeconds < 0f) return;
            if ((touch.screenPosition - touch.startScreenPosition).sqrMagnitude > HoldSlop * HoldSlop)
            {
                _heldSeconds = -1f;
                return;
            }
            _heldSeconds += Time.unscaledDeltaTime;
            if (_heldSeconds < _replaceHoldSeconds) return;
            _heldSeconds = -1f;
            if (_placed) PlaceAgain();
        }

        // Shows the detected planes again; the next tap on one places the target there (the target stays where it is
        // until then).
        public void PlaceAgain()
        {
            _placingAgain = true;
            _lastTap = TapResult.None;
        }

        // Each plane's GameObject active or not, as ARTrackableManager.SetTrackablesActive does but skipping planes
        // already destroyed (a scene unloading) and those already so; while hidden, planes found since come in active
        // and are hidden too (the trackables enumerate without allocating).
        void ShowPlanes(bool show)
        {
            if (_planeManager == null || (show && _planesShown)) return;
            _planesShown = show;
            foreach (ARPlane plane in _planeManager.trackables)
                if (plane != null && plane.gameObject.activeSelf != show) plane.gameObject.SetActive(show);
        }

        void TryPlace(Vector2 screenPosition)
        {
            if (_raycastManager == null || _target == null) return;
            if (!_raycastManager.Raycast(screenPosition, _hits, TrackableType.PlaneWithinPolygon))
            {
                _lastTap = TapResult.Missed;
                return;
            }
            // Closest hit first. Vertical and tilted planes are skipped: water needs a level surface.
            Pose pose = _hits[0].pose;
            // A tap on the placed water makes a ring (false when the point is beside the water or ripples are off).
            if (_placed && !_placingAgain && _target.gameObject.activeInHierarchy && _target.TryGetComponent(out WaterRipples ripples)
                && ripples.Drop(pose.position, TapRingHeight))
            {
                _lastTap = TapResult.None;
                return;
            }
            if (!GestureMath.IsHorizontalSurface(pose.up, _raycastManager.transform.up, _maxTiltDegrees))
            {
                _lastTap = TapResult.NotHorizontal;
                return;
            }
            ReleaseAnchor();
            _target.SetPositionAndRotation(pose.position, pose.rotation);
            AttachAnchor(_hits[0].trackable as ARPlane, pose);
            if (!_target.gameObject.activeSelf) _target.gameObject.SetActive(true);
            _placed = true;
            _placingAgain = false;
            _lastTap = TapResult.None;
            placed?.Invoke(pose);
        }

        // An anchor on the tapped plane at the target's pose, the target its child (kept where it is).
        void AttachAnchor(ARPlane plane, Pose pose)
        {
            if (_anchorManager == null || !_anchorManager.isActiveAndEnabled || _anchorManager.subsystem == null || plane == null) return;
            _anchor = _anchorManager.AttachAnchor(plane, pose);
            if (_anchor == null) return;
            // Should ARCore drop the anchor (a session reset), AR Foundation then leaves its GameObject, and so the
            // target, in place; ReleaseAnchor destroys it.
            _anchor.destroyOnRemoval = false;
            _target.SetParent(_anchor.transform, true);
        }

        // The target back under its own parent (world pose kept), then the anchor removed from the provider and its
        // GameObject destroyed.
        void ReleaseAnchor()
        {
            if (_anchor is null) return;
            if (_anchor != null)
            {
                if (_target != null && _target.parent == _anchor.transform) _target.SetParent(_targetParent, true);
                if (_anchorManager != null && _anchorManager.enabled) _anchorManager.TryRemoveAnchor(_anchor);
                Destroy(_anchor.gameObject);
            }
            _anchor = null;
        }

        string CurrentHint()
        {
            if (_raycastManager == null) return HintNoRaycastManager;
            if (_target == null) return HintNoTarget;
            // The raycast subsystem exists only while an AR provider (ARCore, XR Simulation) is loaded.
            if (_raycastManager.subsystem == null) return HintARNotRunning;
            if (_lastTap == TapResult.Missed) return HintMissed;
            if (_lastTap == TapResult.NotHorizontal) return HintNotHorizontal;
            if (_placingAgain) return HintPlaceAgain;
            if (_placed) return HintPlaced;
            if (_planeManager != null)
            {
                if ((_planeManager.requestedDetectionMode & PlaneDetectionMode.Horizontal) == 0) return HintHorizontalDetectionOff;
                if (_planeManager.trackables.count == 0) return HintNoPlaneYet;
            }
            return HintTapToPlace;
        }

        void OnGUI()
        {
            if (!_showHints || string.IsNullOrEmpty(_hint)) return;
            int fontSize = Mathf.Max(12, Mathf.RoundToInt(Screen.height * 0.022f));
            if (_hintStyle == null)
            {
                _hintStyle = new GUIStyle { wordWrap = true };
                _hintStyle.normal.textColor = Color.white;
            }
            _hintStyle.fontSize = fontSize;

            // Bottom of the safe area (Screen.safeArea has its origin at the bottom left, GUI at the top left).
            Rect safe = Screen.safeArea;
            float margin = fontSize;
            float height = fontSize * 4f;
            var box = new Rect(safe.x + margin, Screen.height - safe.y - margin - height, safe.width - 2f * margin, height);
            GUI.Box(box, string.Empty);
            GUI.Label(new Rect(box.x + margin * 0.5f, box.y + margin * 0.5f, box.width - margin, box.height - margin), _hint, _hintStyle);
        }
    }
}
