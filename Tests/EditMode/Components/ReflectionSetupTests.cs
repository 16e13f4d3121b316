using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // The mirrored camera from the source camera's own matrices (the same-frame AR pose and projection).
    public class ReflectionSetupTests
    {
        static Matrix4x4 View(Vector3 position, Quaternion rotation)
            => Matrix4x4.Scale(new Vector3(1f, 1f, -1f)) * Matrix4x4.TRS(position, rotation, Vector3.one).inverse;

        // An off-centre frustum, as ARCore's projection is (principal point not at the image centre).
        static readonly Matrix4x4 s_OffCentre = Matrix4x4.Frustum(-0.07f, 0.05f, -0.04f, 0.06f, 0.1f, 50f);

        static readonly Vector3 s_CameraPosition = new Vector3(0.2f, 1.5f, -2f);
        static readonly Quaternion s_CameraRotation = Quaternion.Euler(35f, 10f, 0f);

        [Test]
        public void TheMirrorCameraSitsAtTheCameraMirroredBelowTheWater()
        {
            bool ok = ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre,
                new Vector3(0f, 0.25f, 0f), Vector3.up, 0f, out ReflectionView view);
            Assert.That(ok, Is.True);
            Assert.That(Vector3.Distance(view.position, new Vector3(0.2f, -1.0f, -2f)), Is.LessThan(1e-4f));
            // Looking down at the water from above becomes looking up at it from below.
            Vector3 forward = view.rotation * Vector3.forward;
            Vector3 sourceForward = s_CameraRotation * Vector3.forward;
            Assert.That(forward.y, Is.EqualTo(-sourceForward.y).Within(1e-4f));
            Assert.That(forward.x, Is.EqualTo(sourceForward.x).Within(1e-4f));
        }

        [Test]
        public void TheMirrorViewFlipsHandednessSoCullingMustBeInverted()
        {
            // Unity's view matrices already flip z (determinant -1); the mirror flips the sign again.
            Matrix4x4 source = View(s_CameraPosition, s_CameraRotation);
            Assert.That(ReflectionSetup.TryCompute(source, s_OffCentre, Vector3.zero, Vector3.up, 0f, out ReflectionView view), Is.True, "a camera above the water has a mirror view");
            Assert.That(source.determinant, Is.EqualTo(-1f).Within(1e-4f));
            Assert.That(view.worldToCamera.determinant, Is.EqualTo(1f).Within(1e-4f));
        }

        [Test]
        public void TheObliqueProjectionKeepsTheCamerasOwnOffCentreSides()
        {
            // Only the near plane (row 2) changes: rows 0, 1 and 3 of the AR projection stay as they were.
            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.up, 0.01f, out ReflectionView view), Is.True, "a camera above the water has a mirror view");
            for (int row = 0; row < 4; row++)
            {
                if (row == 2) continue;
                Vector4 expected = s_OffCentre.GetRow(row), actual = view.projection.GetRow(row);
                Assert.That(Vector4.Distance(expected, actual), Is.LessThan(1e-6f), "row " + row);
            }
            Assert.That(Vector4.Distance(s_OffCentre.GetRow(2), view.projection.GetRow(2)), Is.GreaterThan(1e-3f));
        }

        [Test]
        public void WhatIsUnderTheWaterIsClippedAndWhatIsAboveIsKept()
        {
            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.up, 0f, out ReflectionView view), Is.True, "a camera above the water has a mirror view");
            Matrix4x4 clip = view.projection * view.worldToCamera;
            // A boat above the water in front of the camera, and a point under the water at the same place.
            Vector4 above = clip * new Vector4(0.2f, 0.3f, 0.5f, 1f);
            Vector4 below = clip * new Vector4(0.2f, -0.3f, 0.5f, 1f);
            Assert.That(above.z / above.w, Is.InRange(-1f, 1f));
            Assert.That(below.z / below.w, Is.LessThan(-1f));
        }

        [Test]
        public void ACameraBelowTheWaterHasNoMirrorView()
        {
            bool ok = ReflectionSetup.TryCompute(View(new Vector3(0f, -1f, -2f), s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.up, 0f, out _);
            Assert.That(ok, Is.False);
        }

        [Test]
        public void NaNInputGivesNoMatricesAtAll()
        {
            Matrix4x4 nanView = View(s_CameraPosition, s_CameraRotation);
            nanView.m03 = float.NaN;
            Assert.That(ReflectionSetup.TryCompute(nanView, s_OffCentre, Vector3.zero, Vector3.up, 0f, out _), Is.False);

            Matrix4x4 nanProjection = s_OffCentre;
            nanProjection.m11 = float.PositiveInfinity;
            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), nanProjection, Vector3.zero, Vector3.up, 0f, out _), Is.False);

            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.zero, 0f, out _), Is.False);
            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, new Vector3(float.NaN, 0f, 0f), Vector3.up, 0f, out _), Is.False);
            Assert.That(ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.up, float.NaN, out _), Is.False);
        }

        [Test]
        public void SuccessfulResultsAreFinite()
        {
            ReflectionSetup.TryCompute(View(s_CameraPosition, s_CameraRotation), s_OffCentre, Vector3.zero, Vector3.up, 0.02f, out ReflectionView view);
            Assert.That(Finite.Is(view.worldToCamera), Is.True);
            Assert.That(Finite.Is(view.projection), Is.True);
            Assert.That(Finite.Is(view.position), Is.True);
        }
    }
}
