using UnityEngine.SceneManagement;

namespace UnityEditor.SceneManagement
{
    public sealed class EditorSceneManager : SceneManager
    {
        public delegate void SceneSavingCallback(Scene scene, string path);

        public delegate void SceneSavedCallback(Scene scene);

        public static event SceneSavingCallback sceneSaving;

        public static event SceneSavedCallback sceneSaved;

        // Unity raises sceneSaving before it writes the scene and sceneSaved after (Scripting Reference,
        // EditorSceneManager.sceneSaving/sceneSaved). The emulation writes no file: what a handler leaves in the
        // scene's objects while sceneSaving runs is what Unity would serialize.
        public static bool SaveScene(Scene scene)
        {
            if (!scene.IsValid()) return false;
            sceneSaving?.Invoke(scene, scene.path);
            sceneSaved?.Invoke(scene);
            return true;
        }
    }
}
