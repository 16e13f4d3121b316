using System;

namespace Unity.XR.CoreUtils.Editor
{
    // As XR Core Utilities 2.5.3's Editor/ProjectValidation/BuildValidationRule.cs: a plain settings object the
    // Project Validation window reads.
    public class BuildValidationRule
    {
        public Func<bool> IsRuleEnabled { get; set; } = () => true;
        public string Category { get; set; }
        public string Message { get; set; }
        public Func<bool> CheckPredicate { get; set; }
        public Action FixIt { get; set; }
        public string FixItMessage { get; set; }
        public bool FixItAutomatic { get; set; } = true;
        public bool Error { get; set; }
        public string HelpText { get; set; }
        public string HelpLink { get; set; }
        public bool SceneOnlyValidation { get; set; }
        public Action OnClick { get; set; }

        public string GetDisplayString() => string.IsNullOrEmpty(Category) ? Message : $"[{Category}] {Message}";
    }
}
