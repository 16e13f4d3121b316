using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // WaterSurface.TryGetPlane: Unity's Plane through the water's centre with its up as the normal.
    public class WaterPlaneTests
    {
        GameObject _object;

        [TearDown]
        public void TearDown()
        {
            if (_object != null) Object.DestroyImmediate(_object);
        }

        [Test]
        public void ThePlaneGoesThroughTheCentreAlongTheWatersUp()
        {
            _object = new GameObject("Water", typeof(MeshFilter), typeof(MeshRenderer));
            var water = _object.AddComponent<WaterSurface>();
            _object.transform.SetPositionAndRotation(new Vector3(1f, 0.5f, -2f), Quaternion.Euler(10f, 30f, 0f));
            Assert.That(water.TryGetPlane(out Plane plane), Is.True);
            Assert.That(Vector3.Distance(plane.normal, water.up), Is.LessThan(1e-6f));
            Assert.That(plane.GetDistanceToPoint(water.center), Is.EqualTo(0f).Within(1e-6f));
            Assert.That(plane.GetDistanceToPoint(water.center + water.up * 0.25f), Is.EqualTo(0.25f).Within(1e-6f));
        }

        [Test]
        public void AWaterWithoutAFinitePoseHasNoPlane()
        {
            _object = new GameObject("Water", typeof(MeshFilter), typeof(MeshRenderer));
            var water = _object.AddComponent<WaterSurface>();
            _object.transform.position = new Vector3(float.NaN, 0f, 0f);
            Assert.That(water.TryGetPlane(out Plane plane), Is.False);
            Assert.That(plane.normal, Is.EqualTo(Vector3.zero));
            Assert.That(plane.distance, Is.EqualTo(0f));
        }
    }
}
