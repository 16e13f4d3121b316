using System;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace UnityEditor.SceneManagement
{
    public abstract class Stage : ScriptableObject
    {
        protected internal abstract bool OnOpenStage();

        protected abstract void OnCloseStage();

        protected internal abstract GUIContent CreateHeaderContent();
    }

    public abstract class PreviewSceneStage : Stage
    {
        protected PreviewSceneStage() { }

        public Scene scene { get; protected set; }

        protected internal override bool OnOpenStage() => true;

        protected override void OnCloseStage() { }
    }

    // Prefab Mode is not emulated; only its save events are, for the harnesses (EmulateSave).
    public sealed class PrefabStage : PreviewSceneStage
    {
        public static event Action<GameObject> prefabSaving;

        public static event Action<GameObject> prefabSaved;

        protected internal override GUIContent CreateHeaderContent() => new GUIContent("Prefab Mode");

        // Prefab Mode's Save: prefabSaving with the contents' root before Unity writes the prefab asset, prefabSaved
        // after (Scripting Reference, PrefabStage.prefabSaving/prefabSaved). Nothing is written.
        internal static void EmulateSave(GameObject prefabContentsRoot)
        {
            prefabSaving?.Invoke(prefabContentsRoot);
            prefabSaved?.Invoke(prefabContentsRoot);
        }
    }
}
