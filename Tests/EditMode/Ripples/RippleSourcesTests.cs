using NUnit.Framework;
using UnityEngine;
using UnityEngine.Experimental.Rendering;

namespace SailingPlus.ARWater.Tests
{
    public class RippleSourcesTests
    {
        static readonly Vector2Int Grid = new Vector2Int(256, 128);

        static bool Cell(Vector3 point, out Vector2 cell, float reach = 0.05f, float radius = 0.03f)
            => RippleSources.TryCell(point, new Vector3(1f, 0.5f, 2f), Vector3.right, Vector3.forward, Vector3.up, new Vector2(2f, 1f), Grid, reach, radius, out cell);

        [Test]
        public void TheWatersUvMapsToCellCentres()
        {
            Assert.That(Cell(new Vector3(1f, 0.5f, 2f), out Vector2 middle));
            Assert.That(middle.x, Is.EqualTo(127.5f).Within(1e-4f));
            Assert.That(middle.y, Is.EqualTo(63.5f).Within(1e-4f));
            Assert.That(Cell(new Vector3(0f, 0.5f, 1.5f), out Vector2 corner), "the -X -Z corner is uv (0, 0)");
            Assert.That(corner.x, Is.EqualTo(-0.5f).Within(1e-4f));
            Assert.That(corner.y, Is.EqualTo(-0.5f).Within(1e-4f));
        }

        [Test]
        public void APointAboveTheWaterOrBesideItTouchesNothing()
        {
            Assert.That(Cell(new Vector3(1f, 0.6f, 2f), out _), Is.False, "above the reach");
            Assert.That(Cell(new Vector3(1f, 0.54f, 2f), out _), Is.True, "within the reach");
            Assert.That(Cell(new Vector3(2.02f, 0.5f, 2f), out _), Is.True, "its patch still overlaps the edge");
            Assert.That(Cell(new Vector3(2.2f, 0.5f, 2f), out _), Is.False, "beside the water");
            Assert.That(Cell(new Vector3(float.NaN, 0.5f, 2f), out _), Is.False);
        }

        [Test]
        public void TheWakeIsProportionalToTheDistanceTravelledAndATeleportMakesNone()
        {
            Assert.That(RippleSources.WakeHeight(40f, 0.01f), Is.EqualTo(-0.4f).Within(1e-6f));
            Assert.That(RippleSources.WakeHeight(40f, 0.02f), Is.EqualTo(-0.8f).Within(1e-6f));
            Assert.That(RippleSources.Travelled(Vector3.zero, new Vector3(0.1f, 0f, 0f), 0.25f), Is.EqualTo(0.1f).Within(1e-6f));
            Assert.That(RippleSources.Travelled(Vector3.zero, new Vector3(1f, 0f, 0f), 0.25f), Is.EqualTo(0f));
        }

        [Test]
        public void ASourcesRadiusIsInCellsAndAtLeastOne()
        {
            Vector4 s = RippleSources.Source(new Vector2(3f, 4f), 0.03f, new Vector2(0.01f, 0.01f), -2f);
            Assert.That(s, Is.EqualTo(new Vector4(3f, 4f, 3f, -2f)));
            Assert.That(RippleSources.Source(Vector2.zero, 0.0001f, new Vector2(0.01f, 0.01f), 1f).z, Is.EqualTo(1f));
        }

        [Test]
        public void TheTextureIsHalfFloatElseFloatElseNone()
        {
            Assert.That(RippleTextureRules.Choose(true, true), Is.EqualTo(GraphicsFormat.R16G16B16A16_SFloat));
            Assert.That(RippleTextureRules.Choose(false, true), Is.EqualTo(GraphicsFormat.R32G32B32A32_SFloat));
            Assert.That(RippleTextureRules.Choose(false, false), Is.EqualTo(GraphicsFormat.None));
        }
    }
}
