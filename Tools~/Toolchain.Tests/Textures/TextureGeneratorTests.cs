using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Images;
using SailingPlus.ARWater.Tools.Textures;
using static SailingPlus.ARWater.Tools.Tests.Textures.TextureChecks;

namespace SailingPlus.ARWater.Tools.Tests.Textures
{
    // The generated textures, checked as the shaders will read them: decoded from the encoded PNG bytes.
    public class TextureGeneratorTests
    {
        static Image Decoded(string fileName) => Png.Decode(Generated.Single(o => o.FileName == fileName).Png);

        static Image FlowMapImage => Decoded(TexturesCommand.FlowMapFile);
        static Image NormalMapImage => Decoded(TexturesCommand.NormalMapFile);
        static Image SunMapImage => Decoded(TexturesCommand.SunMapFile);
        // The caustics the normal map carries in B, as a grey image.
        static Image CausticMapImage
        {
            get
            {
                var normals = NormalMapImage;
                var image = new Image(normals.Width, normals.Height);
                for (int y = 0; y < normals.Height; y++)
                    for (int x = 0; x < normals.Width; x++)
                        image.SetPixel(x, y, normals[x, y, 2], normals[x, y, 2], normals[x, y, 2], 1f);
                return image;
            }
        }

        [Test]
        public void FlowAndNormalMapsTileAcrossTheirEdges()
        {
            Assert.That(Tiles(FlowMapImage, new[] { 0, 1, 3 }, out string flow), Is.True, "flow map: " + flow);
            Assert.That(Tiles(NormalMapImage, new[] { 0, 1 }, out string normal), Is.True, "normal map: " + normal);
        }

        [Test]
        public void TileCheckRejectsANonPeriodicTexture()
        {
            // The same kind of noise sampled over 0.8 of its period: the edges do not meet.
            var image = new Image(128, 128);
            for (int y = 0; y < 128; y++)
                for (int x = 0; x < 128; x++)
                {
                    float v = (float)(PeriodicNoise.Fractal(0.8 * (x + 0.5) / 128, 0.8 * (y + 0.5) / 128, 4, 2, 0.5, 3) * 0.5 + 0.5);
                    image.SetPixel(x, y, v, v, v, 1f);
                }
            Assert.That(Tiles(image, new[] { 0 }, out string message), Is.False, message);
        }

        [Test]
        public void PeriodicNoiseRepeatsExactlyOverOnePeriod()
        {
            for (int k = 0; k < 50; k++)
            {
                double u = k * 0.0173, v = k * 0.0291;
                Assert.That(PeriodicNoise.Fractal(u + 1, v, 3, 3, 0.5, 9), Is.EqualTo(PeriodicNoise.Fractal(u, v, 3, 3, 0.5, 9)).Within(1e-12));
                Assert.That(PeriodicNoise.Fractal(u, v - 2, 3, 3, 0.5, 9), Is.EqualTo(PeriodicNoise.Fractal(u, v, 3, 3, 0.5, 9)).Within(1e-12));
            }
            var values = Enumerable.Range(0, 2000).Select(k => PeriodicNoise.Gradient(k * 0.137, k * 0.071, 8, 1)).ToArray();
            Assert.That(values.Max(), Is.LessThanOrEqualTo(1.0001).And.GreaterThan(0.4));
            Assert.That(values.Min(), Is.GreaterThanOrEqualTo(-1.0001).And.LessThan(-0.4));
        }

        [Test]
        public void NormalMapDecodesToUnitNormalsAroundStraightUp()
        {
            var image = NormalMapImage;
            Assert.That(image.Width, Is.EqualTo(WaterNormalSettings.DefaultSize));
            double sx = 0, sy = 0, sz = 0, tilt = 0, worst = 0;
            int n = image.Width;
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    var (x, y, z) = WaterNormalMap.Decode(image, i, j);
                    worst = Math.Max(worst, Math.Abs(Math.Sqrt(x * x + y * y + z * z) - 1));
                    sx += x;
                    sy += y;
                    sz += z;
                    tilt += x * x + y * y;
                }
            double count = n * n;
            Assert.That(worst, Is.LessThan(0.01), "unit length after 8-bit decoding");
            Assert.That(Math.Abs(sx / count), Is.LessThan(0.01), "mean x");
            Assert.That(Math.Abs(sy / count), Is.LessThan(0.01), "mean y");
            Assert.That(sz / count, Is.GreaterThan(0.9), "mean z: gentle ripples");
            Assert.That(Math.Sqrt(tilt / count), Is.GreaterThan(0.2).And.LessThan(0.4), "RMS tilt: not flat, not rough (RmsSlope 0.3)");
        }

        [Test]
        public void NoSlopeOfTheShippedNormalMapIsClipped()
        {
            // RG hold slopes in -1..1; the generator clips steeper ones, which would flatten the ripples' crests.
            var image = NormalMapImage;
            double steepest = 0;
            for (int y = 0; y < image.Height; y++)
                for (int x = 0; x < image.Width; x++)
                    for (int c = 0; c < 2; c++) steepest = Math.Max(steepest, Math.Abs(image[x, y, c] * 2.0 - 1.0));
            Assert.That(steepest, Is.LessThan(1.0 - 0.5 / 255), "the steepest slope component: no byte at 0 or 255");
            Assert.That(steepest, Is.GreaterThan(0.4), "ripples, not a flat map");
        }

        [Test]
        public void NormalMapUsesUnityTangentSpaceWithGreenUp()
        {
            // Planted heights rising towards +u, then towards +v (the top of the image in the PNG).
            const int n = 16;
            var towardsU = new double[n * n];
            var towardsV = new double[n * n];
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    towardsU[j * n + i] = i / (double)n;
                    towardsV[j * n + i] = j / (double)n;
                }
            var blue = Enumerable.Range(0, n * n).Select(k => k / (float)(n * n)).ToArray();
            var slopeU = WaterNormalMap.NormalsFromHeight(towardsU, n, 0, blue);
            var slopeV = WaterNormalMap.NormalsFromHeight(towardsV, n, 0, blue);

            var a = WaterNormalMap.Decode(slopeU, 5, 5);
            Assert.That(slopeU[5, slopeU.Height - 1 - 5, 0], Is.EqualTo(0f).Within(1e-6), "a slope of 1 is stored as red 0");
            Assert.That(a.x, Is.EqualTo(-Math.Sqrt(0.5)).Within(1e-6), "height rising along +u tilts the normal to -x");
            Assert.That(a.y, Is.EqualTo(0).Within(1e-6));
            var b = WaterNormalMap.Decode(slopeV, 5, 5);
            Assert.That(b.y, Is.EqualTo(-Math.Sqrt(0.5)).Within(1e-6), "height rising along +v tilts the normal to -y");
            Assert.That(b.x, Is.EqualTo(0).Within(1e-6));
            Assert.That(slopeV[5, slopeV.Height - 1 - 5, 1], Is.LessThan(0.5f), "texel j = 5 from the bottom is PNG row height-1-5, green below 0.5");
            Assert.That(b.z, Is.EqualTo(Math.Sqrt(0.5)).Within(1e-6), "normalised with z = 1");
            Assert.That(slopeV[5, slopeV.Height - 1 - 5, 2], Is.EqualTo(blue[5 * n + 5]), "blue = the caustics of texel (5, 5)");
            Assert.That(WaterNormalMap.Caustics(slopeV, 7, 3), Is.EqualTo(blue[3 * n + 7]), "read back from the bottom row up");
        }

        [Test]
        public void FlowMapIsEncodedAroundHalfWithNoNetDrift()
        {
            var image = FlowMapImage;
            Assert.That(image.Width, Is.EqualTo(FlowMapSettings.DefaultSize));
            double su = 0, sv = 0, maxLength = 0;
            int n = image.Width;
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    var (u, v) = FlowMap.Decode(image, i, j);
                    su += u;
                    sv += v;
                    maxLength = Math.Max(maxLength, Math.Sqrt(u * u + v * v));
                }
            Assert.That(Enumerable.Range(0, n * n).Count(k => image.Pixels[k * 4 + 2] != 0f), Is.EqualTo(0), "texels whose blue is not 0");
            Assert.That(Math.Abs(su / (n * n)), Is.LessThan(0.01), "mean U (R = 0.5)");
            Assert.That(Math.Abs(sv / (n * n)), Is.LessThan(0.01), "mean V (G = 0.5)");
            Assert.That(maxLength, Is.InRange(0.95, 1.01), "the strongest flow uses the whole range (MaxFlow 1)");
            float rMin = Enumerable.Range(0, n * n).Min(k => image.Pixels[k * 4]), rMax = Enumerable.Range(0, n * n).Max(k => image.Pixels[k * 4]);
            Assert.That(rMin, Is.LessThan(0.25f), "U reaches strongly negative");
            Assert.That(rMax, Is.GreaterThan(0.75f), "U reaches strongly positive");
        }

        [Test]
        public void FlowMapSwirlsWithoutSourcesOrSinks()
        {
            var image = FlowMapImage;
            double ratio = DivergenceToCurl(image.Width, (i, j) => FlowMap.Decode(image, i, j));
            Assert.That(ratio, Is.LessThan(0.1), "divergence-light");
            TestContext.Out.WriteLine($"flow map: mean |div| / mean |curl| = {ratio:F4}");

            // Planted mistake: the gradient of the same kind of field is all sources and sinks.
            var gradient = DivergenceToCurl(image.Width, (i, j) => { var f = FlowMap.Decode(image, i, j); return (-f.v, f.u); });
            Assert.That(gradient, Is.GreaterThan(1), "a field turned by 90 degrees diverges instead");
        }

        [Test]
        public void FlowMapAlphaIsSmoothNoiseOverTheWholeRange()
        {
            var image = FlowMapImage;
            int n = image.Width;
            var alpha = Enumerable.Range(0, n * n).Select(k => image.Pixels[k * 4 + 3]).ToArray();
            Assert.That(alpha.Min(), Is.EqualTo(0f));
            Assert.That(alpha.Max(), Is.EqualTo(1f));
            Assert.That(alpha.Average(), Is.InRange(0.3, 0.7));
            double neighbour = 0;
            for (int y = 0; y < n; y++)
                for (int x = 0; x < n; x++)
                    neighbour += Math.Abs(image[x, y, 3] - image[(x + 1) % n, y, 3]);
            Assert.That(neighbour / (n * n), Is.LessThan(0.02), "smooth: neighbouring texels differ by under 2% on average");
        }

        [Test]
        public void SunMapIsRadiallySymmetricAndBlackAtTheBorder()
        {
            var image = SunMapImage;
            int n = image.Width;
            Assert.That(n, Is.EqualTo(SunMapSettings.DefaultSize));
            int notGrey = 0, notMirrored = 0, litBorder = 0;
            for (int y = 0; y < n; y++)
                for (int x = 0; x < n; x++)
                {
                    float v = image[x, y, 0];
                    if (image[x, y, 1] != v || image[x, y, 2] != v) notGrey++;
                    if (image[n - 1 - x, y, 0] != v || image[x, n - 1 - y, 0] != v || image[y, x, 0] != v) notMirrored++;
                    if ((x == 0 || y == 0 || x == n - 1 || y == n - 1) && v != 0f) litBorder++;
                }
            Assert.That(notGrey, Is.EqualTo(0), "texels that are not grey (a white sun)");
            Assert.That(notMirrored, Is.EqualTo(0), "texels that differ from their mirror in x, in y or in the diagonal");
            Assert.That(litBorder, Is.EqualTo(0), "border texels that are not black");
            Assert.That(image[n / 2, n / 2, 0], Is.EqualTo(1f), "the sun's centre is full white");

            // Texels at the same distance from the centre have the same brightness, and it falls outwards.
            var byRadius = new SortedDictionary<int, List<float>>();
            for (int y = 0; y < n; y++)
                for (int x = 0; x < n; x++)
                {
                    int r = (int)Math.Round(SunMap.Radius(x, y, n) * n * 2);
                    if (!byRadius.TryGetValue(r, out var list)) byRadius[r] = list = new List<float>();
                    list.Add(image[x, y, 0]);
                }
            float previous = 1f;
            foreach (var ring in byRadius.Values)
            {
                Assert.That(ring.Max() - ring.Min(), Is.LessThanOrEqualTo(0.05f), "one ring, one brightness (within half a texel of radius)");
                Assert.That(ring.Average(), Is.LessThanOrEqualTo(previous + 1e-6), "no brighter further out");
                previous = ring.Average();
            }
        }

        [Test]
        public void GeneratorsRefuseSettingsThatBreakTheirPromises()
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => SunMap.Generate(new SunMapSettings { DiskRadius = 0.45, DiskSoftness = 0.06 }), "no black border");
            Assert.Throws<ArgumentOutOfRangeException>(() => WaterNormalMap.Generate(new WaterNormalSettings { Size = 32, MaxCycles = 40 }), "waves finer than two texels");
            Assert.Throws<ArgumentOutOfRangeException>(() => FlowMap.Generate(new FlowMapSettings { MaxFlow = 1.5 }), "flow outside [0,1] after encoding");
        }
    
        // ---- caustic map ----

        // The caustic map's lit texels (value above threshold): the network the water adds to what lies behind.
        static bool[] Lit(Image image, float threshold)
        {
            var lit = new bool[image.Width * image.Height];
            for (int y = 0; y < image.Height; y++)
                for (int x = 0; x < image.Width; x++)
                    lit[y * image.Width + x] = image[x, y, 0] > threshold;
            return lit;
        }

        [Test]
        public void CausticChannelTiles()
        {
            // The map is periodic by construction (wrapping gradient, splat and filter), but it is noisy at the
            // texel scale, so the seam is judged against the spread of the interior steps only: a real seam (an
            // unwrapped splat or filter) is many standard deviations off.
            var map = CausticMapImage;
            foreach (bool columns in new[] { true, false })
            {
                var interior = Enumerable.Range(0, map.Width - 1).Select(i => LineDifference(map, i, i + 1, columns, new[] { 0 })).ToArray();
                double mean = interior.Average(), sd = Math.Sqrt(interior.Average(d => (d - mean) * (d - mean)));
                double seam = LineDifference(map, map.Width - 1, 0, columns, new[] { 0 });
                Assert.That(seam, Is.LessThan(mean + 4 * sd), $"{(columns ? "columns" : "rows")}: seam {seam:0.####}, interior {mean:0.####} +- {sd:0.####}");
            }
        }

        [Test]
        public void CausticMapConservesTheLightItRefracts()
        {
            // Forward transport moves light, it does not make it: the landed irradiance averages the flat surface's.
            var irradiance = CausticMap.Irradiance(new WaterNormalSettings());
            Assert.That(irradiance.Average(), Is.EqualTo(1.0).Within(1e-9));
            // Focusing: some texels get several times the mean, many less (those store 0: no light added).
            Assert.That(irradiance.Max(), Is.GreaterThan(4.0));
            Assert.That(irradiance.Count(v => v <= 1.0), Is.GreaterThan(irradiance.Length / 3));
            // A flat surface focuses nothing: every texel gets the mean and the map is black.
            var flat = new WaterNormalSettings { Size = 32, MinCycles = 2, MaxCycles = 8, RmsSlope = 1e-12 };
            Assert.That(CausticMap.Irradiance(flat).Max(), Is.EqualTo(1.0).Within(1e-6));
            Assert.That(WaterNormalMap.Generate(flat).Pixels.Where((v, i) => i % 4 == 2).Max(), Is.LessThan(0.5f / 255f), "blue rounds to byte 0");
        }

        // How much the caustics in B follow the focusing of the slopes in RG: the correlation of B with the slopes'
        // convergence (-div of the refracted offset, which is where light gathers a little under the surface).
        static double CausticsToSpread(Image caustics, Image slopes)
        {
            int n = slopes.Width;
            double Slope(int i, int j, int c) => slopes[(i + n) % n, (j + n) % n, c] * 2.0 - 1.0;
            var a = new List<double>();
            var b = new List<double>();
            for (int j = 0; j < n; j++)
                for (int i = 0; i < n; i++)
                {
                    a.Add(caustics[i, j, 2]);
                    // Image rows run top-down, so +v is -row.
                    b.Add((Slope(i + 1, j, 0) - Slope(i - 1, j, 0)) + (Slope(i, j - 1, 1) - Slope(i, j + 1, 1)));
                }
            double ma = a.Average(), mb = b.Average();
            double cov = a.Zip(b, (x, y) => (x - ma) * (y - mb)).Sum();
            return cov / Math.Sqrt(a.Sum(x => (x - ma) * (x - ma)) * b.Sum(y => (y - mb) * (y - mb)));
        }

        [Test]
        public void TheCausticsInBlueAreTheLightTheRipplesInRedAndGreenFocus()
        {
            var map = NormalMapImage;
            double own = CausticsToSpread(map, map);
            var other = WaterNormalMap.Generate(new WaterNormalSettings { Seed = 99 });
            double foreign = CausticsToSpread(other, map);
            TestContext.Progress.WriteLine($"correlation with its own ripples {own:0.###}, with another seed's {foreign:0.###}");
            Assert.That(own, Is.GreaterThan(0.3), "light gathers where its own normals spread");
            Assert.That(Math.Abs(foreign), Is.LessThan(0.1), "and not where another map's do");
        }

        [Test]
        public void CausticMapIsANetworkOfLinesNotSpots()
        {
            // Measure: texels that add light (value above 0.05) are lit; a network keeps most of them (at least
            // 60 %) in one 8-connected component across the wrap, and they are a minority (lines round dark cells,
            // not a sheet: under 40 %).
            var map = CausticMapImage;
            double share = LargestComponentShare(Lit(map, 0.05f), map.Width, map.Height, wrap: true, out int lit);
            Assert.That(share, Is.GreaterThan(0.6), $"the largest connected line holds {share:P0} of {lit} lit texels");
            Assert.That(lit, Is.LessThan(map.Width * map.Height * 40 / 100), "lit texels");
            Assert.That(lit, Is.GreaterThan(map.Width * map.Height / 20), "lit texels");

            // The measure itself: the paper's sun map (one disk) tiled 4 x 4 as blobs, each its own component.
            var sun = SunMapImage;
            var spots = new Image(sun.Width, sun.Height);
            for (int y = 0; y < sun.Height; y++)
                for (int x = 0; x < sun.Width; x++)
                {
                    float v = sun[(x * 4) % sun.Width, (y * 4) % sun.Height, 0];
                    spots.SetPixel(x, y, v, v, v, 1f);
                }
            double spotShare = LargestComponentShare(Lit(spots, 0.05f), spots.Width, spots.Height, wrap: true, out _);
            Assert.That(spotShare, Is.LessThan(0.1), "16 separate spots");
        }
}
}
