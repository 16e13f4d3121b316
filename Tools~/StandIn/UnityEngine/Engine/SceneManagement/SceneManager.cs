namespace UnityEngine.SceneManagement
{
    public class SceneManager
    {
        internal const int EmulatedSceneHandle = 1;

        public static Scene GetActiveScene() => new Scene(EmulatedSceneHandle);
    }
}
