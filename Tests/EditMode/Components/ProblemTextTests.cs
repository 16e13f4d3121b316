using System;
using System.Text;
using NUnit.Framework;

namespace SailingPlus.ARWater.Tests
{
    public class ProblemTextTests
    {
        [Flags]
        enum Sample
        {
            None = 0,
            A = 1 << 0,
            B = 1 << 1,
            C = 1 << 2,
        }

        static string Describe(Sample problems)
        {
            var text = new StringBuilder();
            ProblemText.Append(text, problems, Sample.A, "a");
            ProblemText.Append(text, problems, Sample.B, "b");
            ProblemText.Append(text, problems, Sample.C, "c");
            return text.ToString();
        }

        [Test]
        public void OneLinePerSetFlag_InCallOrder()
        {
            Assert.That(Describe(Sample.None), Is.Empty);
            Assert.That(Describe(Sample.B), Is.EqualTo("b"));
            Assert.That(Describe(Sample.A | Sample.C), Is.EqualTo("a\nc"));
            Assert.That(Describe(Sample.A | Sample.B | Sample.C), Is.EqualTo("a\nb\nc"));
        }

        [Test]
        public void EveryWaterProblemHasItsOwnLine()
        {
            foreach (WaterProblems flag in Enum.GetValues(typeof(WaterProblems)))
            {
                if (flag == WaterProblems.None || flag == WaterProblems.Fatal) continue;
                string line = WaterValidation.Describe(flag);
                Assert.That(line, Is.Not.Empty, flag.ToString());
                Assert.That(line, Does.Not.Contain("\n"), flag.ToString());
            }
        }
    }
}
