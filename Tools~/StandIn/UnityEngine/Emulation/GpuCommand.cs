using System;
using System.Collections.Generic;
using UnityEngine.Rendering;

namespace UnityEngine.Emulation
{
    enum GpuCommandKind { SetRenderTarget, Clear, Blit, PluginEvent }

    sealed class GpuCommand
    {
        internal GpuCommandKind kind;
        internal Texture target, source;
        internal Material material;
        internal int pass = -1;
        internal bool clearDepth, clearColor;
        internal Color color;
        internal IntPtr pluginCallback;
        internal int eventID;
    }

    // What runs executed command buffers: the preview's renderer when installed; the list of executed buffers
    // (with their commands as they were) for tests.
    static class Gpu
    {
        internal interface IExecutor
        {
            void Execute(IReadOnlyList<GpuCommand> commands);
        }

        internal static IExecutor executor;
        internal static readonly List<(string name, GpuCommand[] commands)> executed = new List<(string, GpuCommand[])>();

        // A native plug-in's render-event callback, void (int eventID), is called on the render thread in command order
        // (CommandBuffer.IssuePluginEvent). The emulation has one thread: it calls the function pointer where the
        // command stands.
        // (For a pointer made from a managed delegate .NET hands that delegate back, whatever type is asked for.)
        delegate void RenderEventCallback(int eventId);

        static void CallRenderEvent(IntPtr callback, int eventId)
            => System.Runtime.InteropServices.Marshal.GetDelegateForFunctionPointer(callback, typeof(RenderEventCallback)).DynamicInvoke(eventId);

        static Gpu() => Engine.resetHandlers += executed.Clear;

        internal static void Execute(CommandBuffer buffer)
        {
            GpuCommand[] commands = buffer.m_Commands.ToArray();
            if (executed.Count < 4096) executed.Add((buffer.name, commands));
            foreach (GpuCommand c in commands)
            {
                if (c.kind == GpuCommandKind.SetRenderTarget && c.target is RenderTexture rt && !rt.IsCreated()) rt.Create();
                // A blit into a render texture creates it as a render target does.
                if (c.kind == GpuCommandKind.Blit && c.target is RenderTexture blitTarget && !blitTarget.IsCreated()) blitTarget.Create();
                if (c.kind == GpuCommandKind.PluginEvent && c.pluginCallback != IntPtr.Zero)
                    CallRenderEvent(c.pluginCallback, c.eventID);
            }
            executor?.Execute(commands);
        }
    }
}
