using NUnit.Framework;
using UnityEngine;

namespace SailingPlus.ARWater.Tests
{
    // What the water does with bad input: which problem, which message, which effects switch off.
    public class BadInputTests
    {
        static WaterProblems Validate(Vector2 size, Vector3 position, Vector3 up, bool material = true, bool flow = true,
            bool normal = true, bool urp = true, bool planar = true, WaterQuality quality = WaterQuality.High,
            ReflectionMode reflection = ReflectionMode.Planar)
            => WaterValidation.Validate(material, flow, normal, size, position, up, urp, quality, reflection, planar);

        static readonly WaterEffectToggles s_All = new WaterEffectToggles(true, true, ReflectionMode.Planar, true);

        [Test]
        public void AGoodWaterHasNoProblems()
        {
            Assert.That(Validate(new Vector2(2f, 1f), Vector3.zero, Vector3.up), Is.EqualTo(WaterProblems.None));
            Assert.That(WaterValidation.Describe(WaterProblems.None), Is.Empty);
        }

        [TestCase(0f, 1f)]
        [TestCase(1f, 0f)]
        [TestCase(-1f, 1f)]
        [TestCase(float.NaN, 1f)]
        [TestCase(1f, float.PositiveInfinity)]
        public void ZeroNegativeOrNaNSizeIsFatal(float x, float y)
        {
            WaterProblems p = Validate(new Vector2(x, y), Vector3.zero, Vector3.up);
            Assert.That(p & WaterProblems.ZeroSize, Is.EqualTo(WaterProblems.ZeroSize));
            WaterEffects e = WaterEffects.Resolve(WaterQuality.High, s_All, p);
            Assert.That(e.distortion || e.refraction || e.caustics || e.needsReflectionCamera, Is.False);
        }

        [Test]
        public void NaNPositionOrZeroUpIsAnInvalidTransform()
        {
            Assert.That(Validate(Vector2.one, new Vector3(float.NaN, 0f, 0f), Vector3.up) & WaterProblems.InvalidTransform, Is.Not.EqualTo(WaterProblems.None));
            Assert.That(Validate(Vector2.one, Vector3.zero, Vector3.zero) & WaterProblems.InvalidTransform, Is.Not.EqualTo(WaterProblems.None));
            Assert.That(Validate(Vector2.one, Vector3.zero, new Vector3(0f, float.NaN, 0f)) & WaterProblems.InvalidTransform, Is.Not.EqualTo(WaterProblems.None));
        }

        [Test]
        public void ATiltedOrUpsideDownWaterIsNotHorizontalAndLosesCausticsOnly()
        {
            Vector3 tilted = Quaternion.Euler(10f, 0f, 0f) * Vector3.up;
            WaterProblems p = Validate(Vector2.one, Vector3.zero, tilted);
            Assert.That(p, Is.EqualTo(WaterProblems.NotHorizontal));
            Assert.That(Validate(Vector2.one, Vector3.zero, Vector3.down), Is.EqualTo(WaterProblems.NotHorizontal));

            WaterEffects e = WaterEffects.Resolve(WaterQuality.High, s_All, p);
            Assert.That(e.caustics, Is.False);
            Assert.That(e.needsReflectionCamera && e.refraction && e.distortion, Is.True);
        }

        [Test]
        public void ASlightTiltWithinToleranceIsHorizontal()
        {
            Vector3 slight = Quaternion.Euler(1f, 0f, 0f) * Vector3.up;
            Assert.That(Validate(Vector2.one, Vector3.zero, slight), Is.EqualTo(WaterProblems.None));
        }

        [Test]
        public void AMissingMaterialIsFatalAndHidesTheTextureProblems()
        {
            WaterProblems p = Validate(Vector2.one, Vector3.zero, Vector3.up, material: false, flow: false, normal: false);
            Assert.That(p, Is.EqualTo(WaterProblems.MissingMaterial));
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).refraction, Is.False);
        }

        [Test]
        public void MissingFlowOrNormalMapTurnsDistortionAndTheCausticsItCarriesOff()
        {
            WaterProblems p = Validate(Vector2.one, Vector3.zero, Vector3.up, flow: false);
            Assert.That(p, Is.EqualTo(WaterProblems.MissingFlowMap));
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).distortion, Is.False);
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).caustics, Is.False, "the caustics flow with the ripples");
            p = Validate(Vector2.one, Vector3.zero, Vector3.up, normal: false);
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).distortion, Is.False);
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).caustics, Is.False, "the caustics are the normal map's B");
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, p).refraction, Is.True, "refraction needs neither");
            StringAssert.Contains("Distortion and caustics are off", WaterValidation.Describe(p));
        }

        [Test]
        public void WithoutUrpOrAPlanarReflectionThePlanarTierFallsBackToAnalytic()
        {
            WaterProblems noUrp = Validate(Vector2.one, Vector3.zero, Vector3.up, urp: false);
            Assert.That(noUrp, Is.EqualTo(WaterProblems.PipelineNotUniversal));
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, noUrp).reflection, Is.EqualTo(ReflectionMode.Analytic));

            WaterProblems noReflection = Validate(Vector2.one, Vector3.zero, Vector3.up, planar: false);
            Assert.That(noReflection, Is.EqualTo(WaterProblems.MissingPlanarReflection));
            Assert.That(WaterEffects.Resolve(WaterQuality.High, s_All, noReflection).reflection, Is.EqualTo(ReflectionMode.Analytic));
        }

        [TestCase(WaterQuality.High, ReflectionMode.Analytic)]
        [TestCase(WaterQuality.High, ReflectionMode.Off)]
        [TestCase(WaterQuality.Medium, ReflectionMode.Analytic)]
        [TestCase(WaterQuality.Low, ReflectionMode.Planar)]
        [TestCase(WaterQuality.Low, ReflectionMode.Off)]
        public void WithoutThePlanarTierAMissingPlanarReflectionIsNoProblem(WaterQuality quality, ReflectionMode reflection)
        {
            WaterProblems p = Validate(Vector2.one, Vector3.zero, Vector3.up, planar: false, quality: quality, reflection: reflection);
            Assert.That(p, Is.EqualTo(WaterProblems.None));
            Assert.That(WaterValidation.Describe(p), Is.Empty);
            var toggles = new WaterEffectToggles(true, true, reflection, true);
            Assert.That(WaterEffects.Resolve(quality, toggles, p).reflection, Is.EqualTo(WaterEffects.TierReflection(quality, reflection)));
        }

        [TestCase(WaterQuality.High)]
        [TestCase(WaterQuality.Medium)]
        public void ThePlanarTierWithoutAPlanarReflectionStillWarns(WaterQuality quality)
        {
            WaterProblems p = Validate(Vector2.one, Vector3.zero, Vector3.up, planar: false, quality: quality);
            Assert.That(p, Is.EqualTo(WaterProblems.MissingPlanarReflection));
            Assert.That(WaterValidation.Describe(p), Does.Contain("PlanarReflection"));
            Assert.That(WaterEffects.Resolve(quality, s_All, p).reflection, Is.EqualTo(ReflectionMode.Analytic));
        }

        [Test]
        public void TheTierCapsOnlyPlanarOnLow()
        {
            Assert.That(WaterEffects.TierReflection(WaterQuality.Low, ReflectionMode.Planar), Is.EqualTo(ReflectionMode.Analytic));
            Assert.That(WaterEffects.TierReflection(WaterQuality.Medium, ReflectionMode.Planar), Is.EqualTo(ReflectionMode.Planar));
            Assert.That(WaterEffects.TierReflection(WaterQuality.High, ReflectionMode.Planar), Is.EqualTo(ReflectionMode.Planar));
            Assert.That(WaterEffects.TierReflection(WaterQuality.Low, ReflectionMode.Off), Is.EqualTo(ReflectionMode.Off));
            Assert.That(WaterEffects.TierReflection(WaterQuality.Low, ReflectionMode.Analytic), Is.EqualTo(ReflectionMode.Analytic));
        }

        [Test]
        public void EveryProblemHasItsOwnLine()
        {
            var lines = new System.Collections.Generic.List<string>();
            foreach (WaterProblems flag in new[]
            {
                WaterProblems.MissingMaterial, WaterProblems.ZeroSize, WaterProblems.InvalidTransform, WaterProblems.NotHorizontal,
                WaterProblems.MissingFlowMap, WaterProblems.MissingNormalMap, WaterProblems.PipelineNotUniversal, WaterProblems.MissingPlanarReflection,
            })
            {
                string text = WaterValidation.Describe(flag);
                Assert.That(text, Is.Not.Empty, flag.ToString());
                Assert.That(text, Does.Not.Contain("\n"), flag.ToString());
                lines.Add(text);
            }
            Assert.That(lines, Is.Unique);
            string both = WaterValidation.Describe(WaterProblems.ZeroSize | WaterProblems.NotHorizontal);
            Assert.That(both.Split('\n'), Has.Length.EqualTo(2));
        }

        [Test]
        public void FatalCoversExactlyTheProblemsThatStopTheWater()
        {
            Assert.That(WaterProblems.Fatal, Is.EqualTo(WaterProblems.MissingMaterial | WaterProblems.ZeroSize | WaterProblems.InvalidTransform));
        }
    }
}
