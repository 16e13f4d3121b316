using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using UnityEditor.Build;
using UnityEditor.Build.Reporting;

namespace UnityEditor
{
    // The Editor's domain load and a build's start, for the harnesses: Unity calls every [InitializeOnLoadMethod]
    // after a domain load, and at the start of a player build every IPreprocessBuildWithReport (found by type,
    // created with its parameterless constructor) in callbackOrder; a BuildFailedException stops the build
    // (Scripting Reference: InitializeOnLoadMethodAttribute, IPreprocessBuildWithReport, BuildFailedException).
    static class EditorLoad
    {
        const BindingFlags k_Static = BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;

        internal static void Run(Assembly assembly)
        {
            foreach (Type type in assembly.GetTypes())
                foreach (MethodInfo method in type.GetMethods(k_Static))
                    if (method.GetCustomAttribute<InitializeOnLoadMethodAttribute>() != null) method.Invoke(null, null);
        }

        // The preprocess callbacks of `assembly` for a build of `group`; the exception a callback throws comes out
        // as it is (a BuildFailedException: the build failed).
        internal static void PreprocessBuild(Assembly assembly, BuildTargetGroup group)
        {
            var callbacks = new List<IPreprocessBuildWithReport>();
            foreach (Type type in assembly.GetTypes())
                if (!type.IsAbstract && typeof(IPreprocessBuildWithReport).IsAssignableFrom(type) && type.GetConstructor(Type.EmptyTypes) != null)
                    callbacks.Add((IPreprocessBuildWithReport)Activator.CreateInstance(type));
            var report = new BuildReport(group);
            foreach (IPreprocessBuildWithReport callback in callbacks.OrderBy(c => c.callbackOrder))
            {
                try { callback.OnPreprocessBuild(report); }
                catch (TargetInvocationException e) when (e.InnerException != null) { throw e.InnerException; }
            }
        }
    }
}
