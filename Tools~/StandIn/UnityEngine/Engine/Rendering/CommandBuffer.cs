using System;
using System.Collections.Generic;

namespace UnityEngine.Rendering
{
    // Records commands; Graphics.ExecuteCommandBuffer and ScriptableRenderContext.ExecuteCommandBuffer hand them
    // to the emulated GPU (the preview's renderer draws them; without one they are only counted).
    public class CommandBuffer : IDisposable
    {
        internal static int liveCount;
        internal readonly List<Emulation.GpuCommand> m_Commands = new List<Emulation.GpuCommand>();
        bool m_Released;

        public CommandBuffer() => liveCount++;

        public string name { get; set; } = "Unnamed command buffer";

        public void Clear() => m_Commands.Clear();

        public void SetRenderTarget(RenderTargetIdentifier rt) => m_Commands.Add(new Emulation.GpuCommand { kind = Emulation.GpuCommandKind.SetRenderTarget, target = rt.texture });

        public void ClearRenderTarget(bool clearDepth, bool clearColor, Color backgroundColor)
            => m_Commands.Add(new Emulation.GpuCommand { kind = Emulation.GpuCommandKind.Clear, clearDepth = clearDepth, clearColor = clearColor, color = backgroundColor });

        public void Blit(Texture source, RenderTargetIdentifier dest, Material mat)
            => m_Commands.Add(new Emulation.GpuCommand { kind = Emulation.GpuCommandKind.Blit, source = source, target = dest.texture, material = mat, pass = -1 });

        // pass -1: every pass of the material in turn (Unity's documented default of Blit with a material).
        public void Blit(Texture source, RenderTargetIdentifier dest, Material mat, int pass)
            => m_Commands.Add(new Emulation.GpuCommand { kind = Emulation.GpuCommandKind.Blit, source = source, target = dest.texture, material = mat, pass = pass });

        public void IssuePluginEvent(IntPtr callback, int eventID)
            => m_Commands.Add(new Emulation.GpuCommand { kind = Emulation.GpuCommandKind.PluginEvent, pluginCallback = callback, eventID = eventID });

        public void Release()
        {
            if (m_Released) return;
            m_Released = true;
            liveCount--;
            m_Commands.Clear();
        }

        public void Dispose() => Release();
    }
}
