using NUnit.Framework;
using SailingPlus.ARWater.Samples.ARWaterDemo;
using UnityEngine;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    public class GestureMathTests
    {
        [Test]
        public void PinchFactorIsTheRatioOfFingerDistances()
        {
            float spread = GestureMath.PinchScaleFactor(new Vector2(100, 100), new Vector2(200, 100),
                new Vector2(50, 100), new Vector2(250, 100), 10f);
            float squeeze = GestureMath.PinchScaleFactor(new Vector2(0, 0), new Vector2(0, 400),
                new Vector2(0, 100), new Vector2(0, 200), 10f);
            Assert.That(spread, Is.EqualTo(2f).Within(1e-6f));
            Assert.That(squeeze, Is.EqualTo(0.25f).Within(1e-6f));
        }

        [Test]
        public void PinchFactorDependsOnlyOnDistanceNotOnDirectionOrPosition()
        {
            float factor = GestureMath.PinchScaleFactor(new Vector2(0, 0), new Vector2(30, 40),
                new Vector2(500, 500), new Vector2(500, 600), 10f);
            Assert.That(factor, Is.EqualTo(2f).Within(1e-6f));
        }

        [Test]
        public void PinchFactorIsOneWhenTheStartIsTooCloseOrNotFinite()
        {
            Vector2 a = new Vector2(10, 10);
            Assert.That(GestureMath.PinchScaleFactor(a, a + new Vector2(5, 0), a, a + new Vector2(300, 0), 20f), Is.EqualTo(1f));
            Assert.That(GestureMath.PinchScaleFactor(a, a, a, a + new Vector2(300, 0), 0f), Is.EqualTo(1f));
            Assert.That(GestureMath.PinchScaleFactor(a, new Vector2(float.NaN, 0), a, a, 1f), Is.EqualTo(1f));
            Assert.That(GestureMath.PinchScaleFactor(a, a + new Vector2(100, 0), a, new Vector2(float.PositiveInfinity, 0), 1f), Is.EqualTo(1f));
            Assert.That(GestureMath.PinchScaleFactor(a, a + new Vector2(100, 0), a, a + new Vector2(50, 0), float.NaN), Is.EqualTo(1f));
        }

        [Test]
        public void ClampKeepsTheScaleWithinItsLimits()
        {
            Assert.That(GestureMath.ClampScale(0.1f, 0.25f, 4f), Is.EqualTo(0.25f));
            Assert.That(GestureMath.ClampScale(9f, 0.25f, 4f), Is.EqualTo(4f));
            Assert.That(GestureMath.ClampScale(1.5f, 0.25f, 4f), Is.EqualTo(1.5f));
        }

        [Test]
        public void ClampSwapsReversedLimitsAndNeverReturnsNaN()
        {
            Assert.That(GestureMath.ClampScale(9f, 4f, 0.25f), Is.EqualTo(4f));
            Assert.That(GestureMath.ClampScale(float.NaN, 0.25f, 4f), Is.EqualTo(1f));
            Assert.That(GestureMath.ClampScale(float.NaN, 2f, 4f), Is.EqualTo(2f));
            Assert.That(GestureMath.ClampScale(3f, float.NaN, 2f), Is.EqualTo(2f));
            Assert.That(GestureMath.ClampScale(0.1f, 0.5f, float.NaN), Is.EqualTo(0.5f));
        }

        [Test]
        public void ResizedScaleMultipliesThenClamps()
        {
            Assert.That(GestureMath.ResizedScale(1.5f, 2f, 0.25f, 4f), Is.EqualTo(3f));
            Assert.That(GestureMath.ResizedScale(3f, 2f, 0.25f, 4f), Is.EqualTo(4f));
            Assert.That(GestureMath.ResizedScale(1f, 0.1f, 0.25f, 4f), Is.EqualTo(0.25f));
        }

        [Test]
        public void HorizontalMeansUpWithinTheTiltLimit()
        {
            Vector3 up = Vector3.up;
            Vector3 tilted5 = Quaternion.AngleAxis(5f, Vector3.right) * up;
            Vector3 tilted30 = Quaternion.AngleAxis(30f, Vector3.forward) * up;
            Assert.That(GestureMath.IsHorizontalSurface(up, up, 10f), Is.True);
            Assert.That(GestureMath.IsHorizontalSurface(tilted5 * 3f, up, 10f), Is.True);
            Assert.That(GestureMath.IsHorizontalSurface(tilted30, up, 10f), Is.False);
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.right, up, 10f), Is.False);
            // A ceiling faces down: not a surface to put water on.
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.down, up, 10f), Is.False);
        }

        [Test]
        public void HorizontalFollowsTheGivenWorldUp()
        {
            Vector3 originUp = Quaternion.AngleAxis(90f, Vector3.forward) * Vector3.up;
            Assert.That(GestureMath.IsHorizontalSurface(originUp, originUp, 10f), Is.True);
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.up, originUp, 10f), Is.False);
        }

        [Test]
        public void HorizontalIsFalseForZeroOrNonFiniteVectors()
        {
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.zero, Vector3.up, 10f), Is.False);
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.up, Vector3.zero, 10f), Is.False);
            Assert.That(GestureMath.IsHorizontalSurface(new Vector3(float.NaN, 1f, 0f), Vector3.up, 10f), Is.False);
            Assert.That(GestureMath.IsHorizontalSurface(Vector3.up, Vector3.up, float.NaN), Is.False);
        }
    }
}
