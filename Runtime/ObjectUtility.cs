using UnityEngine;

namespace SailingPlus.ARWater
{
    internal static class ObjectUtility
    {
        // Destroy is deferred and only allowed in Play Mode; edit-mode code (tests, the Editor) must destroy now.
        public static void Destroy(Object obj)
        {
            if (obj == null) return;
            if (Application.isPlaying) Object.Destroy(obj);
            else Object.DestroyImmediate(obj);
        }
    }
}
