using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace SailingPlus.ARWater.Editor
{
    // Draws the setup checker's issues as help boxes with their one-click fix (Crest's IValidated style).
    // It only gathers inputs and shows results; the decisions are SetupRules'.
    internal static class SetupCheckerGUI
    {
        static readonly List<SetupIssue> s_Issues = new List<SetupIssue>();

        public static void Draw(WaterSurface water)
        {
            if (water == null) return;
            SetupContext context = SetupContext.Gather(water);
            SetupRules.Evaluate(context.inputs, s_Issues);
            if (s_Issues.Count == 0) return;

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Setup");
            for (int i = 0; i < s_Issues.Count; i++)
            {
                SetupIssue issue = s_Issues[i];
                EditorGUILayout.HelpBox(issue.message, MessageTypeOf(issue.severity));
                if (issue.fix != SetupFix.None && GUILayout.Button(SetupFixes.Label(issue.fix)))
                {
                    SetupFixes.Apply(issue.fix, context);
                    // A fix that created or imported assets changed what this inspector pass laid out: end the pass
                    // (Unity's pattern after asset work from OnInspectorGUI) instead of drawing on with stale state.
                    if (SetupFixes.CreatesAssets(issue.fix)) GUIUtility.ExitGUI();
                }
            }
        }

        public static MessageType MessageTypeOf(SetupSeverity severity)
        {
            switch (severity)
            {
                case SetupSeverity.Error: return MessageType.Error;
                case SetupSeverity.Warning: return MessageType.Warning;
                default: return MessageType.Info;
            }
        }
    }
}
