using System.Collections.Generic;
using UnityEditor;

namespace Unity.XR.CoreUtils.Editor
{
    // As XR Core Utilities 2.5.3's Editor/ProjectValidation/BuildValidator.cs: rules kept per build target group;
    // a rule fails where it is enabled and its predicate is missing or false (GetCurrentValidationIssues, which the
    // Project Validation window lists). Left out: the prefab-stage skip of scene rules and the analytics.
    public static class BuildValidator
    {
        static readonly Dictionary<BuildTargetGroup, List<BuildValidationRule>> s_PlatformRules = new Dictionary<BuildTargetGroup, List<BuildValidationRule>>();

        internal static Dictionary<BuildTargetGroup, List<BuildValidationRule>> PlatformRules => s_PlatformRules;

        public static void AddRules(BuildTargetGroup group, IEnumerable<BuildValidationRule> rules)
        {
            if (s_PlatformRules.TryGetValue(group, out var groupRules))
                groupRules.AddRange(rules);
            else
                s_PlatformRules.Add(group, new List<BuildValidationRule>(rules));
        }

        internal static void GetCurrentValidationIssues(HashSet<BuildValidationRule> failures, BuildTargetGroup buildTargetGroup)
        {
            failures.Clear();
            if (!s_PlatformRules.TryGetValue(buildTargetGroup, out var rules)) return;
            foreach (var validation in rules)
                if (validation.IsRuleEnabled.Invoke() && (validation.CheckPredicate == null || !validation.CheckPredicate.Invoke()))
                    failures.Add(validation);
        }

        // The window's "Fix All": each issue still failing is fixed in turn (the source's progress bar left out).
        public static void FixIssues(IList<BuildValidationRule> issues, string progressBarTitle = "Fix Project Issues")
        {
            foreach (var issue in issues)
                if (issue.IsRuleEnabled.Invoke() && (issue.CheckPredicate == null || !issue.CheckPredicate.Invoke()))
                    issue.FixIt?.Invoke();
        }

        // A fresh Editor (a domain reload empties the statics).
        internal static void Reset() => s_PlatformRules.Clear();
    }
}
