using System;
using System.Collections.Generic;
using System.Text;
using Unity.XR.CoreUtils.Editor;
using UnityEditor;
using UnityEditor.Build;
using UnityEditor.Build.Reporting;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace SailingPlus.ARWater.Editor
{
    // The setup checker's warnings and errors in XR Core Utils' Project Validation (Project Settings > XR Plug-in
    // Management > Project Validation, Android), one rule per check, for every water in the open scenes under every
    // Quality level's URP asset, with the inspector's fix buttons. A failing error rule also stops an Android build.
    internal static class ARWaterProjectValidation
    {
        public const string Category = "Sailing+ AR Water";

        // A warning or error the checker found: for which water, under which Quality levels' URP asset.
        public readonly struct Finding
        {
            public readonly SetupIssue issue;
            public readonly SetupContext context;
            public readonly string levels;

            public Finding(SetupIssue issue, SetupContext context, string levels)
            {
                this.issue = issue;
                this.context = context;
                this.levels = levels;
            }

            public string Describe() => "'" + context.water.name + "'" + (string.IsNullOrEmpty(levels) ? "" : " (Quality " + levels + ")") + ": " + issue.message;
        }

        static readonly List<Finding> s_Findings = new List<Finding>();
        static readonly List<SetupIssue> s_Issues = new List<SetupIssue>();
        static double s_FindingsTime = double.NegativeInfinity;

        [InitializeOnLoadMethod]
        static void Register() => BuildValidator.AddRules(BuildTargetGroup.Android, CreateRules());

        // One rule per check that can be a warning or an error (the information lines stay in the inspector).
        public static BuildValidationRule[] CreateRules()
        {
            var rules = new List<BuildValidationRule>();
            foreach (SetupCheck check in (SetupCheck[])Enum.GetValues(typeof(SetupCheck)))
            {
                SetupCheck c = check;
                var rule = new BuildValidationRule
                {
                    Category = Category,
                    Message = c.ToString(),
                    IsRuleEnabled = HasWater,
                    SceneOnlyValidation = true,
                };
                // The window reads Message, Error and the fix after the predicate: they follow what it found.
                rule.CheckPredicate = () =>
                {
                    if (!TryFind(c, out Finding finding)) return true;
                    rule.Message = finding.Describe();
                    rule.Error = finding.issue.severity == SetupSeverity.Error;
                    rule.FixItMessage = finding.issue.fix != SetupFix.None ? SetupFixes.Label(finding.issue.fix) : "See the water's inspector (Setup).";
                    rule.FixItAutomatic = finding.issue.fix != SetupFix.None;
                    return false;
                };
                rule.FixIt = () =>
                {
                    if (TryFind(c, out Finding finding) && finding.issue.fix != SetupFix.None)
                    {
                        SetupFixes.Apply(finding.issue.fix, finding.context);
                        Invalidate();
                    }
                };
                rules.Add(rule);
            }
            return rules.ToArray();
        }

        static bool HasWater() => UnityEngine.Object.FindAnyObjectByType<WaterSurface>() != null;

        static bool TryFind(SetupCheck check, out Finding finding)
        {
            // The window asks the rules in their order: the first one of a pass gathers afresh.
            if (check == s_FirstCheck) Invalidate();
            foreach (Finding f in Findings())
                if (f.issue.check == check)
                {
                    finding = f;
                    return true;
                }
            finding = default;
            return false;
        }

        static readonly SetupCheck s_FirstCheck = ((SetupCheck[])Enum.GetValues(typeof(SetupCheck)))[0];

        // Gathered once for the window's pass over every rule, and again after a quarter second, a fix, or a water
        // that was destroyed (another scene opened) for a rule asked alone.
        static List<Finding> Findings()
        {
            double now = EditorApplication.timeSinceStartup;
            bool alive = true;
            foreach (Finding f in s_Findings) alive &= f.context.water != null;
            if (alive && now >= s_FindingsTime && now - s_FindingsTime < 0.25) return s_Findings;
            Evaluate(s_Findings);
            s_FindingsTime = now;
            return s_Findings;
        }

        static void Invalidate() => s_FindingsTime = double.NegativeInfinity;

        // The warnings and errors of every enabled water in the open scenes under each distinct URP asset the Quality
        // levels render with (levels without URP count as "not URP"); an issue the same under every asset is listed once.
        public static void Evaluate(List<Finding> findings)
        {
            findings.Clear();
            string[] names = QualitySettings.names;
            var assets = new List<UniversalRenderPipelineAsset>();
            var levels = new List<string>();
            for (int i = 0; i < Math.Max(names.Length, 1); i++)
            {
                var asset = (names.Length > 0 ? SetupContext.LevelPipeline(i) : GraphicsSettings.defaultRenderPipeline) as UniversalRenderPipelineAsset;
                int at = assets.IndexOf(asset);
                string level = names.Length > 0 ? "'" + names[i] + "'" : "";
                if (at < 0)
                {
                    assets.Add(asset);
                    levels.Add(level);
                }
                else
                {
                    levels[at] += ", " + level;
                }
            }
            foreach (WaterSurface water in UnityEngine.Object.FindObjectsByType<WaterSurface>(FindObjectsSortMode.InstanceID))
            {
                if (!water.isActiveAndEnabled) continue;
                int first = findings.Count;
                for (int a = 0; a < assets.Count; a++)
                {
                    SetupContext context = SetupContext.Gather(water, assets[a]);
                    SetupRules.Evaluate(context.inputs, s_Issues);
                    foreach (SetupIssue issue in s_Issues)
                    {
                        if (issue.severity == SetupSeverity.Info) continue;
                        int same = findings.FindIndex(first, f => f.issue.check == issue.check && f.issue.message == issue.message);
                        if (same < 0) findings.Add(new Finding(issue, context, assets.Count > 1 ? levels[a] : null));
                        else if (findings[same].levels != null) findings[same] = new Finding(findings[same].issue, findings[same].context, findings[same].levels + ", " + levels[a]);
                    }
                }
            }
        }

        // The errors, as one message (null when there are none).
        public static string Errors()
        {
            var findings = new List<Finding>();
            Evaluate(findings);
            StringBuilder text = null;
            foreach (Finding f in findings)
            {
                if (f.issue.severity != SetupSeverity.Error) continue;
                text ??= new StringBuilder("[" + Category + "] The project is not set up for the water (Project Settings > XR Plug-in Management > Project Validation):");
                text.Append("\n- ").Append(f.Describe());
            }
            return text?.ToString();
        }
    }

    // Stops an Android build the water cannot work in (the errors Project Validation lists for the open scenes).
    sealed class ARWaterBuildValidation : IPreprocessBuildWithReport
    {
        public int callbackOrder => 0;

        public void OnPreprocessBuild(BuildReport report)
        {
            if (report.summary.platformGroup != BuildTargetGroup.Android) return;
            string errors = ARWaterProjectValidation.Errors();
            if (errors != null) throw new BuildFailedException(errors);
        }
    }
}
