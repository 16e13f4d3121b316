using System;

namespace UnityEngine.Rendering.Universal
{
    // Declared without its abstract members: the package only compares renderer instances.
    public abstract class ScriptableRenderer : IDisposable
    {
        public ScriptableRenderer(ScriptableRendererData data) => throw StandInEngine.Missing();

        public void Dispose() => throw StandInEngine.Missing();
    }
}
