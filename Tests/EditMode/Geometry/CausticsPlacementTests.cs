using NUnit.Framework;
using UnityEngine;
using static SailingPlus.ARWater.Tests.GeometryTestUtil;

namespace SailingPlus.ARWater.Tests
{
    public class CausticsPlacementTests
    {
        [Test]
        public void PlanePosition_IsTheOffsetUnderTheSurfaceAlongItsUp()
        {
            var rng = new System.Random(41);
            for (int i = 0; i < 300; i++)
            {
                Vector3 water = Point(rng, 20F);
                Vector3 up = UnitVector(rng);
                Assert.That(PlanarReflectionMath.TryMakePlane(water, up, out Vector4 plane), Is.True);
                Vector3 position = CausticsPlacement.PlanePosition(water, up * Range(rng, 0.1F, 10F));
                // Under the water, by the offset, straight below the water's centre.
                Assert.That(PlanarReflectionMath.SignedDistance(plane, position), Is.EqualTo(-CausticsPlacement.SurfaceOffset).Within(1e-5F));
                AreClose(water, position + up * CausticsPlacement.SurfaceOffset, 1e-4F, "straight under the centre");
            }
        }

        [Test]
        public void TheOffsetIsMillimetresNotTheLookupDepth()
        {
            // A quad 0.2 m down showed beyond the water's near edge: the offset must stay far below any depth.
            Assert.That(CausticsPlacement.SurfaceOffset, Is.GreaterThan(0F).And.LessThanOrEqualTo(0.01F));
            Vector3 position = CausticsPlacement.PlanePosition(new Vector3(1F, 0.75F, -2F), Vector3.up);
            AreClose(new Vector3(1F, 0.75F - CausticsPlacement.SurfaceOffset, -2F), position, 1e-6F);
        }

        [Test]
        public void PlanePosition_DegenerateInputGivesAFinitePosition()
        {
            AreClose(new Vector3(0F, -CausticsPlacement.SurfaceOffset, 0F), CausticsPlacement.PlanePosition(Vector3.zero, Vector3.zero), 1e-6F, "zero up: world up");
            AreClose(new Vector3(2F, 1F - CausticsPlacement.SurfaceOffset, 0F), CausticsPlacement.PlanePosition(new Vector3(2F, 1F, 0F), new Vector3(float.NaN, 1F, 0F)), 1e-6F, "NaN up: world up");
            AreClose(new Vector3(0F, -CausticsPlacement.SurfaceOffset, 0F), CausticsPlacement.PlanePosition(new Vector3(float.NaN, 0F, 0F), Vector3.up), 1e-6F, "NaN position: the origin");
            Assert.That(IsFinite(CausticsPlacement.PlanePosition(new Vector3(float.PositiveInfinity, 0F, 0F), Vector3.one)), Is.True);
        }

        [TestCase(0.2F, 0.2F)]
        [TestCase(0F, 0F)]
        [TestCase(3F, 3F)]
        [TestCase(-0.5F, 0F)]
        [TestCase(float.NaN, 0F)]
        [TestCase(float.PositiveInfinity, 0F)]
        public void LookupDepth_IsTheDepthOrZero(float depth, float expected)
            => Assert.That(CausticsPlacement.LookupDepth(depth), Is.EqualTo(expected));

        [Test]
        public void MeshSize_TimesThePlanesScaleIsTheWatersWorldSize()
        {
            var rng = new System.Random(43);
            for (int i = 0; i < 300; i++)
            {
                var worldSize = new Vector2(Range(rng, 0.1F, 20F), Range(rng, 0.1F, 20F));
                var scale = new Vector3(Range(rng, 0.05F, 5F), Range(rng, 0.05F, 5F), Range(rng, 0.05F, 5F));
                if (rng.Next(2) == 0) scale.x = -scale.x; // a mirrored parent
                Vector2 local = CausticsPlacement.MeshSize(worldSize, scale);
                // What renders is the local quad times the plane's lossyScale (x and z: the quad lies in local XZ).
                Assert.That(local.x * Mathf.Abs(scale.x), Is.EqualTo(worldSize.x).Within(1e-3F * worldSize.x));
                Assert.That(local.y * Mathf.Abs(scale.z), Is.EqualTo(worldSize.y).Within(1e-3F * worldSize.y));
            }
        }

        [Test]
        public void MeshSize_UnderTheWaterIsTheWatersOwnSize()
        {
            // The menu's layout: the caustics plane a child of the water (local scale 1), so its lossyScale is the
            // water's and the mesh is the water's `size`, as before.
            var size = new Vector2(3F, 2F);
            var waterScale = new Vector3(2F, 1F, 0.5F);
            var worldSize = new Vector2(size.x * waterScale.x, size.y * waterScale.z);
            Vector2 local = CausticsPlacement.MeshSize(worldSize, waterScale);
            Assert.That(local.x, Is.EqualTo(size.x).Within(1e-5F));
            Assert.That(local.y, Is.EqualTo(size.y).Within(1e-5F));
            // At the scene root with scale 1: the world size itself.
            Vector2 root = CausticsPlacement.MeshSize(worldSize, Vector3.one);
            Assert.That(root.x, Is.EqualTo(worldSize.x).Within(1e-5F));
            Assert.That(root.y, Is.EqualTo(worldSize.y).Within(1e-5F));
        }

        [Test]
        public void MeshSize_DegenerateScaleOrSizeGivesAFiniteSize()
        {
            Vector2 zero = CausticsPlacement.MeshSize(new Vector2(4F, 2F), Vector3.zero);
            Assert.That(zero.x, Is.EqualTo(4F));
            Assert.That(zero.y, Is.EqualTo(2F));
            Vector2 nan = CausticsPlacement.MeshSize(new Vector2(4F, 2F), new Vector3(float.NaN, 1F, float.PositiveInfinity));
            Assert.That(nan.x, Is.EqualTo(4F));
            Assert.That(nan.y, Is.EqualTo(2F));
            Vector2 badSize = CausticsPlacement.MeshSize(new Vector2(float.NaN, float.NegativeInfinity), Vector3.one);
            Assert.That(badSize.x, Is.EqualTo(0F));
            Assert.That(badSize.y, Is.EqualTo(0F));
            // The y scale plays no part: the quad is flat in local XZ.
            Vector2 flat = CausticsPlacement.MeshSize(new Vector2(4F, 2F), new Vector3(2F, 0F, 2F));
            Assert.That(flat.x, Is.EqualTo(2F));
            Assert.That(flat.y, Is.EqualTo(1F));
        }

        // Without the real world's depth the plane keeps its material's queue (AlphaTest: after the virtual opaques);
        // with it in the depth buffer it draws before them (after AR Foundation's background), never later than its
        // material asks.
        [Test]
        public void DrawQueue_IsBeforeTheOpaquesOnlyWithTheRealWorldsDepth()
        {
            Assert.That(CausticsPlacement.DrawQueue(EnvironmentDepthLevel.None, 2450), Is.EqualTo(2450));
            Assert.That(CausticsPlacement.DrawQueue(EnvironmentDepthLevel.DepthBuffer, 2450), Is.EqualTo(1999));
            Assert.That(CausticsPlacement.DrawQueue(EnvironmentDepthLevel.DepthTexture, 2450), Is.EqualTo(1999));
            Assert.That(CausticsPlacement.DrawQueue(EnvironmentDepthLevel.DepthTexture, 1500), Is.EqualTo(1500));
            Assert.That(CausticsPlacement.BeforeOpaquesQueue, Is.GreaterThan(1000), "after the Background queue");
        }
    }
}
