using System;
using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // The part of the reflection texture rendered for a water (ReflectionViewport): exactly the water's bounds, in a
    // texture of at most their texels at the full texture's density, its texels where the full texture's would be, and
    // the water finds them with its UV remap.
    public class ReflectionViewportTests
    {
        static readonly Vector2Int Full = new Vector2Int(540, 1200);

        // x 0.25..0.5 of 540 = 135 texels: 128 <= 135 < 256, a step of 4 -> 132; y 0.4..0.6 of 1200 = about 240
        // texels -> 236 or 240. The viewport is the bounds themselves. Planted: the old padding and snapping up (137 ->
        // 170 texels) fails here.
        [Test]
        public void ThePartIsTheBoundsInATextureOfAtMostTheirTexels()
        {
            var bounds = Rect.MinMaxRect(0.25f, 0.4f, 0.5f, 0.6f);
            ReflectionViewport.Part part = ReflectionViewport.Choose(bounds, Full, Vector2Int.zero);
            AssertSame(part.viewport, bounds, "the viewport");
            Assert.That(part.size.x, Is.EqualTo(132));
            Assert.That(part.size.y, Is.InRange(236, 240));
            Assert.That(ReflectionViewport.Choose(new Rect(0f, 0f, 1f, 1f), Full, Vector2Int.zero).size, Is.EqualTo(Full), "the whole view: the full texture");
            // Bounds past the view's edges are clamped to it.
            ReflectionViewport.Part edge = ReflectionViewport.Choose(Rect.MinMaxRect(0.9f, -0.2f, 1.3f, 0.05f), Full, Vector2Int.zero);
            AssertSame(edge.viewport, Rect.MinMaxRect(0.9f, 0f, 1f, 0.05f), "clamped");
        }

        // For random bounds, full sizes and previous sizes: every texel rendered lies inside the bounds (through the
        // crop and the remap), the texture has at most the bounds' texels at the full density per axis and at most
        // MaximumDensityLoss (and two texels) fewer. Planted: padding by a texel, or snapping the size up, fails the
        // first; a loss of 3 steps, the second.
        [Test]
        public void RandomBoundsRenderOnlyInsideThemAtMostAtTheFullDensity()
        {
            var random = new System.Random(13);
            for (int i = 0; i < 4000; i++)
            {
                var full = new Vector2Int(random.Next(1, 2049), random.Next(1, 2049));
                float x0 = (float)random.NextDouble(), x1 = (float)random.NextDouble();
                float y0 = (float)random.NextDouble(), y1 = (float)random.NextDouble();
                if (x0 == x1 || y0 == y1) continue;
                var bounds = Rect.MinMaxRect(Math.Min(x0, x1), Math.Min(y0, y1), Math.Max(x0, x1), Math.Max(y0, y1));
                var current = random.Next(3) == 0 ? Vector2Int.zero : new Vector2Int(random.Next(1, full.x + 1), random.Next(1, full.y + 1));
                ReflectionViewport.Part part = ReflectionViewport.Choose(bounds, full, current);
                string what = $"bounds {bounds}, full {full}, current {current}: {part.viewport} at {part.size}";

                AssertSame(part.viewport, bounds, what);
                Vector4 transform = ReflectionViewport.UVTransform(part.viewport);
                // The first and the last texel's outer edges, taken back to the screen through the remap.
                float Back(float textureUV, float scale, float offset) => (textureUV - offset) / scale;
                float tolerance = 1e-4f;
                Assert.That(Back(0f, transform.x, transform.z), Is.GreaterThanOrEqualTo(bounds.xMin - tolerance * bounds.width), what);
                Assert.That(Back(1f, transform.x, transform.z), Is.LessThanOrEqualTo(bounds.xMax + tolerance * bounds.width), what);
                Assert.That(Back(0f, transform.y, transform.w), Is.GreaterThanOrEqualTo(bounds.yMin - tolerance * bounds.height), what);
                Assert.That(Back(1f, transform.y, transform.w), Is.LessThanOrEqualTo(bounds.yMax + tolerance * bounds.height), what);

                double neededX = bounds.width * (double)full.x, neededY = bounds.height * (double)full.y;
                Assert.That(part.size.x, Is.GreaterThanOrEqualTo(1).And.LessThanOrEqualTo(Math.Max(1.0, neededX)), what);
                Assert.That(part.size.y, Is.GreaterThanOrEqualTo(1).And.LessThanOrEqualTo(Math.Max(1.0, neededY)), what);
                Assert.That(part.size.x, Is.GreaterThan(neededX * (1.0 - ReflectionViewport.MaximumDensityLoss) - 2.0), what);
                Assert.That(part.size.y, Is.GreaterThan(neededY * (1.0 - ReflectionViewport.MaximumDensityLoss) - 2.0), what);
            }
        }

        // A size that still fits and is at most a step under the snapped one is kept, so a pose moving back and forth
        // across a step creates no texture. Planted: no hysteresis (always the snapped size) fails the first two.
        [Test]
        public void TheTextureKeepsItsSizeWhileItFitsAndIsAtMostAStepSmaller()
        {
            // 135 texels needed: step 4, snapped 132. 128 (a step under) is kept, 127 is not.
            var bounds = Rect.MinMaxRect(0.25f, 0.4f, 0.5f, 0.6f);
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(128, 236)).size, Is.EqualTo(new Vector2Int(128, 236)));
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(135, 236)).size.x, Is.EqualTo(135), "the exact size fits");
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(127, 236)).size.x, Is.EqualTo(132), "too small: back to the snapped size");
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(136, 236)).size.x, Is.EqualTo(132), "larger than the bounds: never denser");

            // Back and forth across a step: after the first change the size stays.
            var wider = Rect.MinMaxRect(0.25f, 0.4f, 0.25f + 137f / 540f, 0.6f);   // about 137 texels: snapped 136
            Vector2Int size = ReflectionViewport.Choose(wider, Full, Vector2Int.zero).size;
            Assert.That(size.x, Is.EqualTo(136));
            int created = 0;
            for (int i = 0; i < 6; i++)
            {
                Vector2Int next = ReflectionViewport.Choose(i % 2 == 0 ? bounds : wider, Full, size).size;
                if (next != size) created++;
                size = next;
            }
            Assert.That(created, Is.EqualTo(1), "one change (136 does not fit 135 texels), then none");
        }

        // Small bounds lose little: the step is relative to the size, not to the full texture.
        [Test]
        public void SmallBoundsKeepAlmostAllTheirTexels()
        {
            var bounds = Rect.MinMaxRect(0.5f, 0.5f, 0.5f + 70f / 540f, 0.5f + 100f / 1200f);   // 70 x 100 texels
            Vector2Int size = ReflectionViewport.Choose(bounds, Full, Vector2Int.zero).size;
            Assert.That(size.x, Is.InRange(68, 70));
            Assert.That(size.y, Is.InRange(98, 100));
        }

        // Bounds that are not finite or empty render the whole texture with the identity remap, the one path for
        // "no bounds" (PlanarReflection passes Rect.zero when ScreenBounds finds none).
        [Test]
        public void BadBoundsRenderTheWholeTexture()
        {
            foreach (var bad in new[]
                     {
                         Rect.zero, new Rect(float.NaN, 0f, 1f, 1f), Rect.MinMaxRect(0.5f, 0.5f, float.PositiveInfinity, 0.6f),
                         Rect.MinMaxRect(0.5f, 0.2f, 0.4f, 0.6f), Rect.MinMaxRect(1.2f, 0.2f, 1.5f, 0.6f), new Rect(0.2f, 0.3f, 0.1f, float.NaN),
                     })
            {
                ReflectionViewport.Part part = ReflectionViewport.Choose(bad, Full, new Vector2Int(100, 100));
                Assert.That(part.size, Is.EqualTo(Full), bad.ToString());
                Assert.That(ReflectionViewport.UVTransform(part.viewport), Is.EqualTo(ReflectionViewport.Whole), bad.ToString());
            }
            // A full size of zero (an unknown camera) counts as one texel.
            Assert.That(ReflectionViewport.Choose(Rect.zero, Vector2Int.zero, Vector2Int.zero).size, Is.EqualTo(Vector2Int.one));
            Assert.That(ReflectionViewport.UVTransform(new Rect(0.2f, 0.2f, 0f, 0.5f)), Is.EqualTo(ReflectionViewport.Whole), "an empty viewport: no infinite scale");
        }

        // The cropped projection draws each point at the texel of the part where the full projection puts it in the
        // viewport, and the UV remap the water uses finds it there. Planted: a crop offset by the wrong sign (or the
        // remap's offset not divided by the viewport's size) misses by the viewport's position.
        [Test]
        public void TheCroppedProjectionAndTheUVRemapAgreeWithTheFullTexture()
        {
            Matrix4x4 projection = Matrix4x4.Perspective(60f, 540f / 1200f, 0.05f, 30f);
            projection.m02 = 0.03f;   // an off-centre AR projection
            var viewport = Rect.MinMaxRect(0.13f, 0.27f, 0.71f, 0.66f);
            Matrix4x4 cropped = ReflectionViewport.Crop(projection, viewport);
            Vector4 transform = ReflectionViewport.UVTransform(viewport);
            foreach (var p in new[] { new Vector3(0.1f, -0.2f, -1.5f), new Vector3(-0.3f, 0.05f, -2f), new Vector3(0f, 0f, -0.5f) })
            {
                Vector2 fullUV = UV(projection, p);
                Vector2 partUV = UV(cropped, p);
                Vector2 remapped = ReflectionViewport.TextureUV(fullUV, transform);
                Assert.That(partUV.x, Is.EqualTo(remapped.x).Within(1e-4f), "u of " + p);
                Assert.That(partUV.y, Is.EqualTo(remapped.y).Within(1e-4f), "v of " + p);
                // Where it lies in the viewport.
                Assert.That(partUV.x, Is.EqualTo((fullUV.x - viewport.x) / viewport.width).Within(1e-4f));
                Assert.That(partUV.y, Is.EqualTo((fullUV.y - viewport.y) / viewport.height).Within(1e-4f));
            }
            // The viewport's corners are the cropped view's.
            Assert.That(ReflectionViewport.TextureUV(viewport.min, transform).x, Is.EqualTo(0f).Within(1e-6f));
            Assert.That(ReflectionViewport.TextureUV(viewport.max, transform).y, Is.EqualTo(1f).Within(1e-6f));
            // Depth (and with it the oblique near plane) is the full projection's.
            Assert.That(cropped.GetRow(2), Is.EqualTo(projection.GetRow(2)));
            Assert.That(cropped.GetRow(3), Is.EqualTo(projection.GetRow(3)));
        }

        [Test]
        public void TheWholeTextureRemapsToItself()
        {
            var whole = new Rect(0f, 0f, 1f, 1f);
            Assert.That(ReflectionViewport.UVTransform(whole), Is.EqualTo(ReflectionViewport.Whole));
            Matrix4x4 projection = Matrix4x4.Perspective(60f, 0.45f, 0.05f, 30f);
            Assert.That(ReflectionViewport.Crop(projection, whole), Is.EqualTo(projection));
        }

        static void AssertSame(Rect actual, Rect expected, string what)
        {
            Assert.That(actual.xMin, Is.EqualTo(expected.xMin).Within(1e-6f), what);
            Assert.That(actual.yMin, Is.EqualTo(expected.yMin).Within(1e-6f), what);
            Assert.That(actual.xMax, Is.EqualTo(expected.xMax).Within(1e-6f), what);
            Assert.That(actual.yMax, Is.EqualTo(expected.yMax).Within(1e-6f), what);
        }

        static Vector2 UV(Matrix4x4 projection, Vector3 viewPoint)
        {
            Vector4 clip = projection * new Vector4(viewPoint.x, viewPoint.y, viewPoint.z, 1f);
            return new Vector2(clip.x / clip.w * 0.5f + 0.5f, clip.y / clip.w * 0.5f + 0.5f);
        }
    }
}
