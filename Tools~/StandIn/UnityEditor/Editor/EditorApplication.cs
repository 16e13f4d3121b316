using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using UnityEngine;

namespace UnityEditor
{
    public sealed class EditorApplication
    {
        static readonly System.Diagnostics.Stopwatch s_SinceStartup = System.Diagnostics.Stopwatch.StartNew();

        // Seconds since the Editor started: here, since the emulation was loaded.
        public static double timeSinceStartup => s_SinceStartup.Elapsed.TotalSeconds;

        public static event Action<PlayModeStateChange> playModeStateChanged;

        // Pressing Play: Unity raises ExitingEditMode before it leaves Edit Mode (and before the scenes are kept for
        // the return), EnteredPlayMode once playing (Scripting Reference, EditorApplication.playModeStateChanged). The
        // harnesses raise it; Play Mode itself is entered by the engine emulation.
        internal static void RaisePlayModeStateChanged(PlayModeStateChange state) => playModeStateChanged?.Invoke(state);

        // Asks for one run of the player loop in Edit Mode. The emulation runs it on every frame a test or the
        // preview steps, so there is nothing to queue.
        public static void QueuePlayerLoopUpdate() { }

        // Finds the static [MenuItem(path)] method in the loaded assemblies and calls it (with a MenuCommand whose
        // context is null, as the main menu passes, where it takes one). A [MenuItem(path, true)] validate function
        // that returns false disables the item: it is not run and the call returns false, as for a path no
        // method declares. The whole call is one undo group.
        public static bool ExecuteMenuItem(string menuItemPath)
        {
            MethodInfo item = MenuItems.Find(menuItemPath, validate: false);
            if (item == null) return false;
            MethodInfo validate = MenuItems.Find(menuItemPath, validate: true);
            var command = new MenuCommand(null);
            if (validate != null && !(bool)MenuItems.Invoke(validate, command)) return false;
            Undo.BeginGroup();
            try { MenuItems.Invoke(item, command); }
            finally { Undo.EndGroup(); }
            return true;
        }
    }

    static class MenuItems
    {
        const BindingFlags k_Static = BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;
        static readonly Dictionary<Assembly, List<(MenuItem attribute, MethodInfo method)>> s_ByAssembly = new Dictionary<Assembly, List<(MenuItem, MethodInfo)>>();

        internal static MethodInfo Find(string path, bool validate)
        {
            foreach (Assembly a in AppDomain.CurrentDomain.GetAssemblies())
                foreach ((MenuItem attribute, MethodInfo method) in Of(a))
                    if (attribute.menuItem == path && attribute.validate == validate) return method;
            return null;
        }

        static List<(MenuItem, MethodInfo)> Of(Assembly a)
        {
            lock (s_ByAssembly)
            {
                if (s_ByAssembly.TryGetValue(a, out var items)) return items;
                items = new List<(MenuItem, MethodInfo)>();
                if (!a.IsDynamic && a.GetReferencedAssemblies().Any(r => r.Name == "UnityEditor"))
                {
                    Type[] types;
                    try { types = a.GetTypes(); }
                    catch (ReflectionTypeLoadException e) { types = e.Types.Where(t => t != null).ToArray(); }
                    foreach (Type t in types)
                        foreach (MethodInfo m in t.GetMethods(k_Static))
                            foreach (MenuItem attribute in m.GetCustomAttributes<MenuItem>(false))
                                items.Add((attribute, m));
                }
                s_ByAssembly[a] = items;
                return items;
            }
        }

        // An exception in a menu item is logged (the Editor's console), not thrown at the caller.
        internal static object Invoke(MethodInfo method, MenuCommand command)
        {
            object[] args = method.GetParameters().Length == 1 ? new object[] { command } : null;
            try { return method.Invoke(null, args); }
            catch (TargetInvocationException e) when (e.InnerException != null)
            {
                Debug.LogException(e.InnerException);
                return method.ReturnType == typeof(bool) ? (object)false : null;
            }
        }
    }
}
