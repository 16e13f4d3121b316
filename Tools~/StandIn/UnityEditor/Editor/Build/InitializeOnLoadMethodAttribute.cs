using System;

namespace UnityEditor
{
    // A static method Unity calls after every domain load in the Editor (EditorLoad.Run below stands in for that).
    [AttributeUsage(AttributeTargets.Method)]
    public class InitializeOnLoadMethodAttribute : Attribute
    {
    }
}
