using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // The part of the reflection texture rendered for a water (ReflectionViewport): it holds the water's bounds, its
    // texels lie where the full texture's would, and the water finds them with its UV remap.
    public class ReflectionViewportTests
    {
        static readonly Vector2Int Full = new Vector2Int(540, 1200);
        const int Step = (540 + ReflectionViewport.GridCells - 1) / ReflectionViewport.GridCells;   // 34
        const int StepY = 1200 / ReflectionViewport.GridCells;                                       // 75

        [Test]
        public void ThePartHoldsTheBoundsWithPaddingAndSnapsItsSizeToTheGrid()
        {
            // x 0.25..0.5 of 540 = 135..270, padded 134..271 (137 texels) -> 5 steps = 170; y 0.4..0.6 of 1200, padded
            // from 479 (about 243 texels) -> 4 steps = 300.
            RectInt part = ReflectionViewport.Choose(Rect.MinMaxRect(0.25f, 0.4f, 0.5f, 0.6f), Full, Vector2Int.zero);
            Assert.That(part, Is.EqualTo(new RectInt(134, 479, 5 * Step, 4 * StepY)));
        }

        [Test]
        public void APartRunningPastTheFarEdgeMovesBackInsideAndTheWholeViewIsTheWholeTexture()
        {
            RectInt edge = ReflectionViewport.Choose(Rect.MinMaxRect(0.9f, 0.95f, 1f, 1f), Full, Vector2Int.zero);
            Assert.That(edge.xMax, Is.EqualTo(540));
            Assert.That(edge.yMax, Is.EqualTo(1200));
            Assert.That(edge.xMin, Is.LessThanOrEqualTo(485));    // floor(0.9 * 540) - 1
            Assert.That(edge.yMin, Is.LessThanOrEqualTo(1139));   // floor(0.95 * 1200) - 1
            Assert.That(ReflectionViewport.Choose(new Rect(0f, 0f, 1f, 1f), Full, Vector2Int.zero), Is.EqualTo(new RectInt(0, 0, 540, 1200)));
        }

        [Test]
        public void TheTextureKeepsItsSizeWhileTheBoundsFitAndAreAtMostAStepSmaller()
        {
            var bounds = Rect.MinMaxRect(0.25f, 0.4f, 0.5f, 0.6f);     // needs 137 x 242, snapped 170 x 300
            var current = new Vector2Int(6 * Step, 5 * StepY);           // a step more on each axis
            Assert.That(ReflectionViewport.Choose(bounds, Full, current).size, Is.EqualTo(current));
            // Two steps more: too wasteful, back to the snapped size.
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(7 * Step, 6 * StepY)).size, Is.EqualTo(new Vector2Int(5 * Step, 4 * StepY)));
            // Too small to hold the bounds: grows.
            Assert.That(ReflectionViewport.Choose(bounds, Full, new Vector2Int(136, 241)).size, Is.EqualTo(new Vector2Int(5 * Step, 4 * StepY)));
        }

        [Test]
        public void BadBoundsRenderTheWholeTexture()
        {
            var whole = new RectInt(0, 0, 540, 1200);
            Assert.That(ReflectionViewport.Choose(Rect.zero, Full, Vector2Int.zero), Is.EqualTo(whole));
            Assert.That(ReflectionViewport.Choose(new Rect(float.NaN, 0f, 1f, 1f), Full, Vector2Int.zero), Is.EqualTo(whole));
            Assert.That(ReflectionViewport.Choose(Rect.MinMaxRect(0.5f, 0.5f, float.PositiveInfinity, 0.6f), Full, Vector2Int.zero).width, Is.EqualTo(540));
        }

        // The cropped projection draws each point at the texel of the part where the full projection puts it in the full
        // texture, and the UV remap the water uses finds it there. Planted: a crop offset by the wrong sign (or the
        // remap's offset not divided by the part's size) misses by the part's position.
        [Test]
        public void TheCroppedProjectionAndTheUVRemapAgreeWithTheFullTexture()
        {
            Matrix4x4 projection = Matrix4x4.Perspective(60f, 540f / 1200f, 0.05f, 30f);
            projection.m02 = 0.03f;   // an off-centre AR projection
            var part = new RectInt(68, 300, 340, 525);
            Matrix4x4 cropped = ReflectionViewport.Crop(projection, part, Full);
            Vector4 transform = ReflectionViewport.UVTransform(part, Full);
            foreach (var p in new[] { new Vector3(0.1f, -0.2f, -1.5f), new Vector3(-0.3f, 0.05f, -2f), new Vector3(0f, 0f, -0.5f) })
            {
                Vector2 fullUV = UV(projection, p);
                Vector2 partUV = UV(cropped, p);
                Vector2 remapped = ReflectionViewport.TextureUV(fullUV, transform);
                Assert.That(partUV.x, Is.EqualTo(remapped.x).Within(1e-4f), "u of " + p);
                Assert.That(partUV.y, Is.EqualTo(remapped.y).Within(1e-4f), "v of " + p);
                // The same texel: full texture pixel minus the part's corner.
                Assert.That(partUV.x * part.width, Is.EqualTo(fullUV.x * Full.x - part.x).Within(1e-2f));
                Assert.That(partUV.y * part.height, Is.EqualTo(fullUV.y * Full.y - part.y).Within(1e-2f));
            }
            // Depth (and with it the oblique near plane) is the full projection's.
            Assert.That(cropped.GetRow(2), Is.EqualTo(projection.GetRow(2)));
            Assert.That(cropped.GetRow(3), Is.EqualTo(projection.GetRow(3)));
        }

        [Test]
        public void TheWholeTextureRemapsToItself()
        {
            var whole = new RectInt(0, 0, 540, 1200);
            Assert.That(ReflectionViewport.UVTransform(whole, Full), Is.EqualTo(ReflectionViewport.Whole));
            Matrix4x4 projection = Matrix4x4.Perspective(60f, 0.45f, 0.05f, 30f);
            Assert.That(ReflectionViewport.Crop(projection, whole, Full), Is.EqualTo(projection));
        }

        static Vector2 UV(Matrix4x4 projection, Vector3 viewPoint)
        {
            Vector4 clip = projection * new Vector4(viewPoint.x, viewPoint.y, viewPoint.z, 1f);
            return new Vector2(clip.x / clip.w * 0.5f + 0.5f, clip.y / clip.w * 0.5f + 0.5f);
        }
    }
}
