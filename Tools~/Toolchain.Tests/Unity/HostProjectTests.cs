using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // The host project that Tools~/unity/run-unity-tests and the Unity CI workflow build around the package.
    // Unity itself cannot run here; these tests check everything up to starting it, with a fake Editor.
    public class HostProjectTests
    {
        const string PackageName = "com.sailingplus.arwater";

        static string Script => Path.Combine(RepoPaths.Tools, "unity", "run-unity-tests");
        static string Template => Path.Combine(RepoPaths.Root, "Packages", "manifest.json");

        string _temp;

        [SetUp]
        public void SetUp()
        {
            _temp = Path.Combine(Path.GetTempPath(), "arwater-host-tests-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_temp);
        }

        [TearDown]
        public void TearDown()
        {
            if (Directory.Exists(_temp)) Directory.Delete(_temp, true);
        }

        static Dictionary<string, string> Dependencies(string manifestPath)
        {
            using JsonDocument doc = JsonDocument.Parse(File.ReadAllText(manifestPath));
            return doc.RootElement.GetProperty("dependencies").EnumerateObject().ToDictionary(p => p.Name, p => p.Value.GetString());
        }

        [Test]
        public void TemplateTestsThePackageWithTheVersionsItDependsOn()
        {
            Dictionary<string, string> deps = Dependencies(Template);
            using JsonDocument package = JsonDocument.Parse(File.ReadAllText(Path.Combine(RepoPaths.Root, "package.json")));
            foreach (JsonProperty dep in package.RootElement.GetProperty("dependencies").EnumerateObject())
                Assert.That(deps[dep.Name], Is.EqualTo(dep.Value.GetString()), dep.Name);

            Assert.That(deps[PackageName], Does.StartWith("file:"));
            using JsonDocument manifest = JsonDocument.Parse(File.ReadAllText(Template));
            string[] testables = manifest.RootElement.GetProperty("testables").EnumerateArray().Select(e => e.GetString()).ToArray();
            Assert.That(testables, Is.EqualTo(new[] { PackageName }));
        }

        [Test]
        public void TemplateUsesThePackageVersionsTheApiListsWereTakenFrom()
        {
            // The stand-in and the API checks mirror these exact versions; a manifest bump without new lists
            // would test against an API nobody checked.
            var sources = new HashSet<string>();
            using (TextReader reader = RepoPaths.OpenUnityApi("csharp-api.tsv"))
            {
                reader.ReadLine();
                for (string line; (line = reader.ReadLine()) != null;) sources.Add(line.Substring(0, line.IndexOf('\t')));
            }
            foreach (KeyValuePair<string, string> dep in Dependencies(Template))
            {
                if (dep.Key == PackageName || dep.Key.StartsWith("com.unity.modules.", StringComparison.Ordinal)) continue;
                Assert.That(sources, Does.Contain(dep.Key + "@" + dep.Value), "no API list for " + dep.Key + " " + dep.Value);
            }
        }

        [Test]
        public void PrepareOnlyPointsThePackageAtThisCheckout()
        {
            string host = Path.Combine(_temp, "host");
            Result r = Run(Script, "--prepare-only", host);
            Assert.That(r.ExitCode, Is.EqualTo(0), r.Output);

            Dictionary<string, string> written = Dependencies(Path.Combine(host, "Packages", "manifest.json"));
            Dictionary<string, string> template = Dependencies(Template);
            Assert.That(written[PackageName], Is.EqualTo("file:" + RepoPaths.Root));
            Assert.That(written.Keys, Is.EquivalentTo(template.Keys));
            foreach (string name in template.Keys.Where(n => n != PackageName))
                Assert.That(written[name], Is.EqualTo(template[name]), name);
            Assert.That(Directory.Exists(Path.Combine(host, "Assets")), Is.True);
        }

        [Test]
        public void RelativePrepareResolvesToThisCheckoutFromThePackagesFolder()
        {
            string host = Path.Combine(_temp, "work", "host");
            Result r = Run(Script, "--prepare-only", host, "--relative");
            Assert.That(r.ExitCode, Is.EqualTo(0), r.Output);

            string reference = Dependencies(Path.Combine(host, "Packages", "manifest.json"))[PackageName];
            Assert.That(reference, Does.StartWith("file:.."));
            string resolved = Path.GetFullPath(Path.Combine(host, "Packages", reference.Substring("file:".Length)));
            Assert.That(resolved.TrimEnd('/'), Is.EqualTo(RepoPaths.Root.TrimEnd('/')));
        }

        [Test]
        public void RunsEditModeWithoutGraphicsThenPlayModeWithGraphics()
        {
            string results = Path.Combine(_temp, "results");
            Result r = RunWithFakeUnity(results, editStatus: 0, playStatus: 0);
            Assert.That(r.ExitCode, Is.EqualTo(0), r.Output);

            string[] calls = File.ReadAllLines(Path.Combine(_temp, "calls.log"));
            Assert.That(calls.Length, Is.EqualTo(3), string.Join("\n", calls));
            Assert.That(calls[0], Does.Contain("-batchmode").And.Contain("-createProject").And.Contain("-quit"));
            Assert.That(calls[1], Does.Contain("-runTests").And.Contain("-testPlatform EditMode").And.Contain("-nographics")
                .And.Contain("-testResults " + Path.Combine(results, "editmode.xml")).And.Contain("-logFile -"));
            Assert.That(calls[2], Does.Contain("-runTests").And.Contain("-testPlatform PlayMode").And.Not.Contain("-nographics")
                .And.Contain("-testResults " + Path.Combine(results, "playmode.xml")));
            Assert.That(File.Exists(Path.Combine(results, "editmode.xml")), Is.True);
            Assert.That(File.Exists(Path.Combine(results, "playmode.xml")), Is.True);
            Assert.That(r.Output, Does.Contain("results: " + Path.Combine(results, "playmode.xml")));

            // Unity saw our manifest, not the one -createProject wrote.
            Dictionary<string, string> seen = Dependencies(Path.Combine(_temp, "seen-EditMode.json"));
            Assert.That(seen[PackageName], Is.EqualTo("file:" + RepoPaths.Root));
        }

        [Test]
        public void FailingTestsFailTheScriptAndBothPlatformsStillRun()
        {
            Result edit = RunWithFakeUnity(Path.Combine(_temp, "r1"), editStatus: 2, playStatus: 0);
            Assert.That(edit.ExitCode, Is.EqualTo(2), edit.Output);
            Assert.That(edit.Output, Does.Contain("EditMode tests failed, PlayMode passed"));

            Result play = RunWithFakeUnity(Path.Combine(_temp, "r2"), editStatus: 0, playStatus: 3);
            Assert.That(play.ExitCode, Is.EqualTo(3), play.Output);
            Assert.That(play.Output, Does.Contain("EditMode passed, PlayMode run failed"));
        }

        [Test]
        public void WithoutAnEditorItSaysWhatItNeeds()
        {
            Result r = Run(Script, Path.Combine(_temp, "no-such-unity"));
            Assert.That(r.ExitCode, Is.EqualTo(1));
            Assert.That(r.Output, Does.Contain("not an executable"));

            Result none = Run(Script);
            Assert.That(none.ExitCode, Is.EqualTo(1));
            Assert.That(none.Output, Does.Contain("UNITY_EDITOR"));
        }

        // A stand-in Editor: logs its arguments, lays out -createProject, writes -testResults, exits as told.
        const string FakeUnity = @"#!/usr/bin/env bash
echo ""$*"" >> ""$FAKE_DIR/calls.log""
project=''; results=''; platform=''
while [ $# -gt 0 ]; do
  case ""$1"" in
    -createProject) mkdir -p ""$2/Packages"" ""$2/Assets""; echo '{""dependencies"":{}}' > ""$2/Packages/manifest.json""; shift 2 ;;
    -projectPath) project=""$2""; shift 2 ;;
    -testResults) results=""$2""; shift 2 ;;
    -testPlatform) platform=""$2""; shift 2 ;;
    *) shift ;;
  esac
done
if [ -n ""$results"" ]; then
  cp ""$project/Packages/manifest.json"" ""$FAKE_DIR/seen-$platform.json""
  echo '<test-run />' > ""$results""
  var=""FAKE_STATUS_$platform""; exit ""${!var}""
fi
exit 0
";

        Result RunWithFakeUnity(string results, int editStatus, int playStatus)
        {
            if (OperatingSystem.IsWindows())
            {
                Assert.Ignore("run-unity-tests is a bash script; these tests run where bash does.");
                return default;
            }
            string unity = Path.Combine(_temp, "Unity");
            File.WriteAllText(unity, FakeUnity.Replace("\r\n", "\n"));
            File.SetUnixFileMode(unity, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
            File.Delete(Path.Combine(_temp, "calls.log"));
            var env = new Dictionary<string, string>
            {
                ["FAKE_DIR"] = _temp,
                ["FAKE_STATUS_EditMode"] = editStatus.ToString(),
                ["FAKE_STATUS_PlayMode"] = playStatus.ToString(),
                // PlayMode wants a display on Linux; the fake Editor needs none.
                ["DISPLAY"] = ":0",
                ["TMPDIR"] = _temp,
            };
            return Run(env, Script, unity, "--results", results);
        }

        readonly struct Result
        {
            public Result(int exitCode, string output) { ExitCode = exitCode; Output = output; }
            public int ExitCode { get; }
            public string Output { get; }
        }

        static Result Run(string file, params string[] args) => Run(new Dictionary<string, string>(), file, args);

        static Result Run(Dictionary<string, string> env, string file, params string[] args)
        {
            if (OperatingSystem.IsWindows()) Assert.Ignore("run-unity-tests is a bash script; these tests run where bash does.");
            var psi = new ProcessStartInfo("bash") { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
            psi.ArgumentList.Add(file);
            foreach (string a in args) psi.ArgumentList.Add(a);
            psi.Environment.Remove("UNITY_EDITOR");
            foreach (KeyValuePair<string, string> e in env) psi.Environment[e.Key] = e.Value;
            using Process p = Process.Start(psi);
            var stderr = p.StandardError.ReadToEndAsync();
            string stdout = p.StandardOutput.ReadToEnd();
            p.WaitForExit();
            return new Result(p.ExitCode, stdout + stderr.Result);
        }

        // The host project is created with -createProject (the Built-in pipeline) and gets only the package
        // manifest, so a Play Mode test that renders must make URP active itself (Tests/PlayMode/TestPipeline.cs),
        // or it would be ignored and the run would still pass.
        [Test]
        public void PlayModeTestsThatRenderActivateUrpThemselves()
        {
            string folder = Path.Combine(RepoPaths.Root, "Tests", "PlayMode");
            var rendering = Directory.GetFiles(folder, "*.cs")
                .Where(f => File.ReadAllText(f).Contains("WaterScene.Create(", StringComparison.Ordinal)).ToList();
            Assert.That(rendering, Is.Not.Empty);
            foreach (string file in rendering)
            {
                string text = File.ReadAllText(file);
                Assert.That(text, Does.Contain("new TestPipeline()"), file);
                Assert.That(text, Does.Contain(".Activate()"), file);
                Assert.That(text, Does.Contain(".Restore()"), file);
                Assert.That(text, Does.Not.Contain("GraphicsSettings.currentRenderPipeline is UniversalRenderPipelineAsset"), file + " ignores its tests where URP is not already active");
            }
            string pipeline = File.ReadAllText(Path.Combine(folder, "TestPipeline.cs"));
            Assert.That(pipeline, Does.Contain("GraphicsSettings.defaultRenderPipeline = _savedDefault"));
            Assert.That(pipeline, Does.Contain("QualitySettings.renderPipeline = _savedQuality"));
        }
    }
}
