using System.Collections.Generic;
using NUnit.Framework;
using SailingPlus.ARWater.AR;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.XR.ARFoundation;

namespace SailingPlus.ARWater.Tests
{
    public class EstimatedLightTests
    {
        static readonly LightSettings s_Authored = new LightSettings
        {
            rotation = Quaternion.Euler(50f, -30f, 0f),
            color = new Color(1f, 0.956f, 0.839f, 1f),
            intensity = 1.2f,
            useColorTemperature = false,
            colorTemperature = 6570f,
        };

        static SphericalHarmonicsL2 Probe(float scale)
        {
            var sh = new SphericalHarmonicsL2();
            for (int rgb = 0; rgb < 3; rgb++)
                for (int c = 0; c < 9; c++)
                    sh[rgb, c] = scale * (1 + rgb + c * 0.1f);
            return sh;
        }

        static LightEstimateFields MergeOne(ARLightEstimationData data, out LightEstimate target, float multiplier = 1f)
        {
            target = default;
            return EstimatedLight.Merge(ref target, data, multiplier);
        }

        static void AssertSame(LightSettings actual, LightSettings expected, string because)
        {
            Assert.That(Quaternion.Angle(actual.rotation, expected.rotation), Is.LessThan(1e-3f), because + ": rotation");
            Assert.That(actual.color, Is.EqualTo(expected.color), because + ": colour");
            Assert.That(actual.intensity, Is.EqualTo(expected.intensity), because + ": intensity");
            Assert.That(actual.useColorTemperature, Is.EqualTo(expected.useColorTemperature), because + ": use colour temperature");
            Assert.That(actual.colorTemperature, Is.EqualTo(expected.colorTemperature), because + ": colour temperature");
        }

        [Test]
        public void AnEmptyEstimateChangesNothingAndLeavesTheAuthoredLight()
        {
            Assert.That(MergeOne(new ARLightEstimationData(), out LightEstimate target), Is.EqualTo(LightEstimateFields.None));
            Assert.That(target.fields, Is.EqualTo(LightEstimateFields.None));
            AssertSame(EstimatedLight.Apply(s_Authored, target), s_Authored, "no estimate");
        }

        // Which estimate fields are present -> which parts of the light are applied, and only those.
        public static IEnumerable<TestCaseData> SingleFields()
        {
            yield return new TestCaseData(new ARLightEstimationData { averageBrightness = 0.5f }, LightEstimateFields.Intensity).SetName("averageBrightness -> intensity");
            yield return new TestCaseData(new ARLightEstimationData { averageIntensityInLumens = 900f }, LightEstimateFields.Intensity).SetName("averageIntensityInLumens -> intensity");
            yield return new TestCaseData(new ARLightEstimationData { mainLightIntensityLumens = 1200f }, LightEstimateFields.Intensity).SetName("mainLightIntensityLumens -> intensity");
            yield return new TestCaseData(new ARLightEstimationData { averageMainLightBrightness = 0.7f }, LightEstimateFields.Intensity).SetName("averageMainLightBrightness -> intensity");
            yield return new TestCaseData(new ARLightEstimationData { colorCorrection = new Color(0.9f, 1f, 1.1f, 0.46f) }, LightEstimateFields.Color).SetName("colorCorrection -> colour");
            yield return new TestCaseData(new ARLightEstimationData { mainLightColor = new Color(1f, 0.8f, 0.6f) }, LightEstimateFields.Color).SetName("mainLightColor -> colour");
            yield return new TestCaseData(new ARLightEstimationData { averageColorTemperature = 4000f }, LightEstimateFields.ColorTemperature).SetName("averageColorTemperature -> colour temperature");
            yield return new TestCaseData(new ARLightEstimationData { mainLightDirection = new Vector3(0.3f, -0.8f, 0.5f) }, LightEstimateFields.Direction).SetName("mainLightDirection -> rotation");
            yield return new TestCaseData(new ARLightEstimationData { ambientSphericalHarmonics = Probe(0.4f) }, LightEstimateFields.AmbientProbe).SetName("ambientSphericalHarmonics -> ambient probe");
        }

        [TestCaseSource(nameof(SingleFields))]
        public void EachPresentFieldDrivesItsPartOfTheLightAndNothingElse(ARLightEstimationData data, LightEstimateFields field)
        {
            Assert.That(MergeOne(data, out LightEstimate target), Is.EqualTo(field));
            Assert.That(target.fields, Is.EqualTo(field));
            LightSettings applied = EstimatedLight.Apply(s_Authored, target);
            Assert.That(Quaternion.Angle(applied.rotation, s_Authored.rotation) > 1e-3f, Is.EqualTo(field == LightEstimateFields.Direction), "rotation changed");
            Assert.That(applied.color != s_Authored.color, Is.EqualTo(field == LightEstimateFields.Color), "colour changed");
            Assert.That(applied.intensity != s_Authored.intensity, Is.EqualTo(field == LightEstimateFields.Intensity), "intensity changed");
            Assert.That(applied.useColorTemperature, Is.EqualTo(field == LightEstimateFields.ColorTemperature), "colour temperature on");
        }

        [Test]
        public void TheHdrEstimateDrivesDirectionIntensityColourAndAmbientTogether()
        {
            var data = new ARLightEstimationData
            {
                mainLightDirection = new Vector3(0f, -1f, 1f),
                mainLightIntensityLumens = 1000f,
                mainLightColor = new Color(1f, 0.9f, 0.8f),
                ambientSphericalHarmonics = Probe(0.2f),
            };
            Assert.That(MergeOne(data, out LightEstimate target), Is.EqualTo(LightEstimateFields.Direction | LightEstimateFields.Intensity
                | LightEstimateFields.Color | LightEstimateFields.AmbientProbe));
            Assert.That(target.intensity, Is.EqualTo(0.5f).Within(1e-6f), "1000 lm is AR Foundation's brightness 0.5");
            Assert.That(target.ambientProbe, Is.EqualTo(Probe(0.2f)));
        }

        [Test]
        public void TheMainLightsBrightnessWinsOverTheFramesAverage()
        {
            MergeOne(new ARLightEstimationData { averageBrightness = 0.9f, averageMainLightBrightness = 0.25f }, out LightEstimate target);
            Assert.That(target.intensity, Is.EqualTo(0.25f).Within(1e-6f));
        }

        [TestCase(0f, 0f)]
        [TestCase(500f, 0.25f)]
        [TestCase(2000f, 1f)]
        [TestCase(8000f, 1f)]
        public void MainLightLumensBecomeAnIntensityOfUpToOne(float lumens, float intensity)
        {
            MergeOne(new ARLightEstimationData { mainLightIntensityLumens = lumens }, out LightEstimate target);
            Assert.That(target.intensity, Is.EqualTo(intensity).Within(1e-6f));
            MergeOne(new ARLightEstimationData { mainLightIntensityLumens = lumens }, out target, 3f);
            Assert.That(target.intensity, Is.EqualTo(3f * intensity).Within(1e-5f), "times the multiplier");
        }

        [Test]
        public void TheFramesAverageBrightnessIsLinearisedAndTakenRelativeToMiddleGrey()
        {
            // A frame exposed to middle grey (18 % linear, ~0.46 in gamma) keeps the multiplier's intensity.
            float middleGrey = Mathf.LinearToGammaSpace(EstimatedLight.MiddleGrey);
            Assert.That(EstimatedLight.IntensityFromBrightness(middleGrey, 1f), Is.EqualTo(1f).Within(1e-4f));
            Assert.That(EstimatedLight.IntensityFromBrightness(middleGrey, 2f), Is.EqualTo(2f).Within(1e-4f));
            // Gamma, not linear: half the gamma value is about a fifth of the light.
            float half = EstimatedLight.IntensityFromBrightness(middleGrey * 0.5f, 1f);
            Assert.That(half, Is.InRange(0.18f, 0.25f));
            Assert.That(EstimatedLight.IntensityFromBrightness(0f, 1f), Is.EqualTo(0f));
            Assert.That(EstimatedLight.IntensityFromBrightness(1f, 1f), Is.EqualTo(1f / EstimatedLight.MiddleGrey).Within(1e-4f));
            Assert.That(EstimatedLight.IntensityFromBrightness(1f, 100f), Is.EqualTo(EstimatedLight.MaximumIntensity));
            Assert.That(EstimatedLight.IntensityFromBrightness(0.5f, float.NaN), Is.EqualTo(0f));
            Assert.That(EstimatedLight.IntensityFromBrightness(0.5f, -1f), Is.EqualTo(0f));
        }

        [Test]
        public void TheColourCorrectionIsGammaLikeLightColorAndAssignedAsItIs()
        {
            // The correction's alpha (platform-specific) is dropped.
            MergeOne(new ARLightEstimationData { colorCorrection = new Color(0.8f, 1f, 1.2f, 0.46f) }, out LightEstimate target);
            Assert.That(target.color, Is.EqualTo(new Color(0.8f, 1f, 1.2f, 1f)), "gamma space in, gamma space (Light.color) out: no conversion");
            MergeOne(new ARLightEstimationData { colorCorrection = new Color(-0.2f, 1f, 0.9f) }, out target);
            Assert.That(target.color, Is.EqualTo(new Color(0f, 1f, 0.9f, 1f)), "negative components clamped");
        }

        [Test]
        public void TheMainLightColourIsLinearAndWinsOverTheCorrection()
        {
            // Linear channel intensities (2, 1, 0.5): the hue (1, 0.5, 0.25) gamma-encoded, whatever the colour correction.
            MergeOne(new ARLightEstimationData { colorCorrection = new Color(0.8f, 1f, 1.2f), mainLightColor = new Color(2f, 1f, 0.5f) }, out LightEstimate target);
            Assert.That(target.color.r, Is.EqualTo(1f).Within(1e-5f));
            Assert.That(target.color.g, Is.EqualTo(0.7353569f).Within(1e-4f), "sRGB encoding of linear 0.5");
            Assert.That(target.color.b, Is.EqualTo(0.5370987f).Within(1e-4f), "sRGB encoding of linear 0.25");
            Assert.That(target.color.a, Is.EqualTo(1f));
            MergeOne(new ARLightEstimationData { mainLightColor = new Color(-1f, 0.3f, 0f) }, out target);
            Assert.That(target.color, Is.EqualTo(new Color(0f, 1f, 0f, 1f)), "negative channels clamped, then normalised");
        }

        [Test]
        public void TheMainLightColourConversionGivesBackTheLinearHueInBothColourSpaces()
        {
            var linear = new Color(0.9f, 0.6f, 0.3f);
            Color lightColor = EstimatedLight.MainLightColor(linear);
            // Linear project (URP sets GraphicsSettings.lightsUseLinearIntensity): Unity lights with color.linear * intensity.
            Color lit = lightColor.linear;
            Assert.That(lit.r, Is.EqualTo(1f).Within(1e-4f));
            Assert.That(lit.g, Is.EqualTo(0.6f / 0.9f).Within(1e-4f));
            Assert.That(lit.b, Is.EqualTo(0.3f / 0.9f).Within(1e-4f));
            // Gamma project: shading is in gamma space, so the colour is the gamma encoding of that hue itself.
            Assert.That(lightColor.g, Is.EqualTo(Mathf.LinearToGammaSpace(0.6f / 0.9f)).Within(1e-5f));
            // Brightness is the intensity's: a brighter light of the same hue gives the same colour; no light, black.
            Color brighter = EstimatedLight.MainLightColor(new Color(9f, 6f, 3f));
            Assert.That(new[] { brighter.r, brighter.g, brighter.b }, Is.EqualTo(new[] { lightColor.r, lightColor.g, lightColor.b }).Within(1e-6f));
            Assert.That(EstimatedLight.MainLightColor(new Color(0f, 0f, 0f)), Is.EqualTo(new Color(0f, 0f, 0f, 1f)));
        }

        [Test]
        public void AColourTemperatureTurnsItOnWithinUnitysRange()
        {
            MergeOne(new ARLightEstimationData { averageColorTemperature = 500f }, out LightEstimate target);
            LightSettings s = EstimatedLight.Apply(s_Authored, target);
            Assert.That(s.useColorTemperature, Is.True);
            Assert.That(s.colorTemperature, Is.EqualTo(EstimatedLight.MinimumColorTemperature));
            MergeOne(new ARLightEstimationData { averageColorTemperature = 5200f }, out target);
            Assert.That(EstimatedLight.Apply(s_Authored, target).colorTemperature, Is.EqualTo(5200f));
        }

        [TestCase(0.3f, -0.8f, 0.5f)]
        [TestCase(0f, -1f, 0f)]
        [TestCase(0f, 1f, 0f)]
        [TestCase(1e-4f, -1f, 0f)]
        [TestCase(-1f, 0f, 0f)]
        [TestCase(0f, 0f, 7f)]
        public void TheMainLightDirectionBecomesTheLightsForward(float x, float y, float z)
        {
            var direction = new Vector3(x, y, z);
            Assert.That(EstimatedLight.TryRotation(direction, out Quaternion rotation), Is.True);
            Assert.That(GeometryTestUtil.IsFinite(rotation), Is.True);
            Vector3 forward = rotation * Vector3.forward;
            Assert.That(Vector3.Angle(forward, direction), Is.LessThan(0.05f), "forward " + forward);
            Assert.That((rotation * Vector3.up).y, Is.GreaterThanOrEqualTo(-1e-4f), "the light is not rolled upside down");
        }

        [Test]
        public void AZeroOrBrokenDirectionKeepsTheLastRotation()
        {
            var target = new LightEstimate();
            EstimatedLight.Merge(ref target, new ARLightEstimationData { mainLightDirection = new Vector3(0f, -1f, 1f) }, 1f);
            Quaternion last = target.rotation;
            foreach (var bad in new[] { Vector3.zero, new Vector3(1e-9f, 0f, 0f), new Vector3(float.NaN, -1f, 0f), new Vector3(0f, float.PositiveInfinity, 0f) })
            {
                Assert.That(EstimatedLight.TryRotation(bad, out Quaternion r), Is.False, bad.ToString());
                Assert.That(r, Is.EqualTo(Quaternion.identity));
                Assert.That(EstimatedLight.Merge(ref target, new ARLightEstimationData { mainLightDirection = bad }, 1f), Is.EqualTo(LightEstimateFields.None));
                Assert.That(target.rotation, Is.EqualTo(last), "kept");
                Assert.That(target.Has(LightEstimateFields.Direction), Is.True, "still estimated");
            }
        }

        [Test]
        public void NonFiniteValuesAreIgnoredAndFieldsMissingFromAFrameKeepTheirLastValue()
        {
            var target = new LightEstimate();
            EstimatedLight.Merge(ref target, new ARLightEstimationData { averageMainLightBrightness = 0.6f, mainLightColor = new Color(1f, 0.5f, 0.5f), ambientSphericalHarmonics = Probe(1f) }, 1f);
            var broken = Probe(1f);
            broken[1, 4] = float.NaN;
            var provided = EstimatedLight.Merge(ref target, new ARLightEstimationData
            {
                averageMainLightBrightness = float.NaN,
                mainLightColor = new Color(float.NaN, 1f, 1f),
                averageColorTemperature = float.PositiveInfinity,
                ambientSphericalHarmonics = broken,
            }, 1f);
            Assert.That(provided, Is.EqualTo(LightEstimateFields.None));
            Assert.That(target.intensity, Is.EqualTo(0.6f).Within(1e-6f));
            Assert.That(new[] { target.color.r, target.color.g, target.color.b }, Is.EqualTo(new[] { 1f, 0.7353569f, 0.7353569f }).Within(1e-4f),
                "the first frame's (linear 1, 0.5, 0.5, gamma-encoded)");
            Assert.That(target.ambientProbe, Is.EqualTo(Probe(1f)));
            Assert.That(target.Has(LightEstimateFields.ColorTemperature), Is.False);

            // An empty frame keeps everything.
            Assert.That(EstimatedLight.Merge(ref target, new ARLightEstimationData(), 1f), Is.EqualTo(LightEstimateFields.None));
            Assert.That(target.fields, Is.EqualTo(LightEstimateFields.Intensity | LightEstimateFields.Color | LightEstimateFields.AmbientProbe));
        }

        [Test]
        public void TheSmoothingFactorIsExponentialInDt()
        {
            Assert.That(EstimatedLight.SmoothingFactor(0.3f, 0.3f), Is.EqualTo(1f - Mathf.Exp(-1f)).Within(1e-6f));
            Assert.That(EstimatedLight.SmoothingFactor(0f, 0.3f), Is.EqualTo(0f));
            Assert.That(EstimatedLight.SmoothingFactor(-0.1f, 0.3f), Is.EqualTo(0f));
            Assert.That(EstimatedLight.SmoothingFactor(float.NaN, 0.3f), Is.EqualTo(0f));
            Assert.That(EstimatedLight.SmoothingFactor(0.016f, 0f), Is.EqualTo(1f), "no smoothing: snap");
            Assert.That(EstimatedLight.SmoothingFactor(0.016f, float.NaN), Is.EqualTo(1f));
            Assert.That(EstimatedLight.SmoothingFactor(float.PositiveInfinity, 0.3f), Is.EqualTo(1f));
        }

        static LightEstimate Estimate(float intensity, Color color, Quaternion rotation, float probe) => new LightEstimate
        {
            fields = LightEstimateFields.Intensity | LightEstimateFields.Color | LightEstimateFields.Direction | LightEstimateFields.AmbientProbe,
            intensity = intensity,
            color = color,
            rotation = rotation,
            ambientProbe = Probe(probe),
        };

        static LightEstimate Run(LightEstimate from, LightEstimate to, float seconds, int frames, float smoothingTime)
        {
            float dt = seconds / frames;
            for (int i = 0; i < frames; i++) from = EstimatedLight.Step(from, to, EstimatedLight.SmoothingFactor(dt, smoothingTime));
            return from;
        }

        [TestCase(1)]
        [TestCase(2)]
        [TestCase(7)]
        [TestCase(60)]
        public void SmoothingCoversTheSameWayInTheSameTimeAtAnyFrameRate(int frames)
        {
            var from = Estimate(0.2f, new Color(1f, 0.5f, 0.25f), Quaternion.Euler(30f, 0f, 0f), 0.1f);
            var to = Estimate(1.2f, new Color(0.5f, 1f, 1f), Quaternion.Euler(70f, 90f, 0f), 1.1f);
            LightEstimate once = Run(from, to, 0.25f, 1, 0.3f);
            LightEstimate many = Run(from, to, 0.25f, frames, 0.3f);
            float share = 1f - Mathf.Exp(-0.25f / 0.3f);
            Assert.That(many.intensity, Is.EqualTo(0.2f + share * 1f).Within(1e-4f));
            Assert.That(many.intensity, Is.EqualTo(once.intensity).Within(1e-4f));
            Assert.That(many.color.r, Is.EqualTo(once.color.r).Within(1e-4f));
            Assert.That(many.ambientProbe[2, 8], Is.EqualTo(once.ambientProbe[2, 8]).Within(1e-4f));
            Assert.That(Quaternion.Angle(many.rotation, once.rotation), Is.LessThan(0.05f), "slerp composes the same way");
            Assert.That(GeometryTestUtil.IsFinite(many.rotation), Is.True);
        }

        [Test]
        public void TheFirstEstimateIsTakenAtOnceAndLaterOnesAreSmoothed()
        {
            var first = Estimate(1.5f, Color.red, Quaternion.Euler(45f, 10f, 0f), 0.5f);
            LightEstimate current = EstimatedLight.Step(default, first, 0.1f);
            Assert.That(current.fields, Is.EqualTo(first.fields));
            Assert.That(current.intensity, Is.EqualTo(1.5f));
            Assert.That(current.color, Is.EqualTo(Color.red));
            Assert.That(current.ambientProbe, Is.EqualTo(Probe(0.5f)));

            var second = Estimate(0.5f, Color.blue, Quaternion.Euler(45f, 10f, 0f), 0.5f);
            current = EstimatedLight.Step(current, second, 0.1f);
            Assert.That(current.intensity, Is.EqualTo(1.4f).Within(1e-5f));
            Assert.That(EstimatedLight.Step(current, second, 0f).intensity, Is.EqualTo(current.intensity), "dt 0: nothing moves");
            Assert.That(EstimatedLight.Step(current, second, float.NaN).intensity, Is.EqualTo(current.intensity));
        }

        [Test]
        public void DisablingPutsTheAuthoredLightBack()
        {
            // What the component writes while running (the estimated fields over the authored light) and on disable
            // (the authored light: the estimate with no field).
            var running = EstimatedLight.Apply(s_Authored, Estimate(0.4f, Color.cyan, Quaternion.Euler(80f, 0f, 0f), 1f));
            Assert.That(running.intensity, Is.EqualTo(0.4f));
            AssertSame(EstimatedLight.Apply(s_Authored, new LightEstimate()), s_Authored, "restored");
        }

        [Test]
        public void TheTogglesLetThroughTheirFields()
        {
            Assert.That(EstimatedLight.Enabled(true, true, true, true), Is.EqualTo(LightEstimateFields.Direction | LightEstimateFields.Intensity
                | LightEstimateFields.Color | LightEstimateFields.ColorTemperature | LightEstimateFields.AmbientProbe));
            Assert.That(EstimatedLight.Enabled(false, false, false, false), Is.EqualTo(LightEstimateFields.None));
            Assert.That(EstimatedLight.Enabled(false, false, true, false), Is.EqualTo(LightEstimateFields.Color | LightEstimateFields.ColorTemperature));
            Assert.That(EstimatedLight.Enabled(true, false, false, true), Is.EqualTo(LightEstimateFields.Direction | LightEstimateFields.AmbientProbe));
        }

        [Test]
        public void AFramesWorkAllocatesNothing()
        {
            var data = new ARLightEstimationData
            {
                mainLightDirection = new Vector3(0.2f, -0.9f, 0.3f),
                mainLightIntensityLumens = 1500f,
                mainLightColor = new Color(1f, 0.9f, 0.8f),
                ambientSphericalHarmonics = Probe(0.3f),
                averageBrightness = 0.4f,
                colorCorrection = new Color(0.9f, 1f, 1.05f, 0.4f),
                averageColorTemperature = 5000f,
            };
            var target = new LightEstimate();
            var current = new LightEstimate();
            LightSettings applied = s_Authored;
            long bytes = Allocations.OfSecondRun(() =>
            {
                for (int i = 0; i < 100; i++)
                {
                    EstimatedLight.Merge(ref target, data, 1f);
                    current = EstimatedLight.Step(current, target, EstimatedLight.SmoothingFactor(1f / 60f, 0.3f));
                    applied = EstimatedLight.Apply(s_Authored, current);
                }
            });
            Assert.That(bytes, Is.Zero);
            Assert.That(applied.intensity, Is.EqualTo(0.75f).Within(1e-3f));
        }
    }
}
