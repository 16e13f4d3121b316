namespace UnityEngine.SceneManagement
{
    // The emulated engine has one scene, the one every GameObject lives in (SceneManager.GetActiveScene); a Scene is
    // a handle to it, compared by handle as Unity's struct is (UnityCsReference SceneManager/Scene.cs).
    public struct Scene
    {
        internal Scene(int handle) { m_Handle = handle; }

        int m_Handle;

        public int handle => m_Handle;

        public bool IsValid() => m_Handle != 0;

        // The emulated scene was never saved to a file: Unity's path of an untitled scene is empty.
        public string path => string.Empty;

        public static bool operator ==(Scene lhs, Scene rhs) => lhs.m_Handle == rhs.m_Handle;

        public static bool operator !=(Scene lhs, Scene rhs) => lhs.m_Handle != rhs.m_Handle;

        public override int GetHashCode() => m_Handle;

        public override bool Equals(object other) => other is Scene s && s.m_Handle == m_Handle;
    }
}
