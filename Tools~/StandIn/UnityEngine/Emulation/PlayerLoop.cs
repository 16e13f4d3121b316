using System;
using System.Collections.Generic;

namespace UnityEngine.Emulation
{
    // One frame of Unity's player loop, stepped by a test or the preview: Start for scripts not yet started,
    // Update, the caller's coroutines (yield return null resumes after Update), LateUpdate, the delayed destroys,
    // rendering (Application.onBeforeRender, then the render pipeline for the cameras), WaitForEndOfFrame,
    // and the destroys requested while rendering.
    static class PlayerLoop
    {
        static readonly List<MonoBehaviour> s_Scripts = new List<MonoBehaviour>();

        internal static double time, unscaledTime;
        internal static float deltaTime, timeScale = 1f;
        // Time.captureDeltaTime: when above 0, every frame the runner steps advances exactly this much.
        internal static float captureDeltaTime;
        internal static int frameCount;
        internal static bool inFrame;

        static PlayerLoop() => Engine.resetHandlers += Reset;

        static void Reset()
        {
            s_Scripts.Clear();
            time = unscaledTime = 0;
            deltaTime = 0f;
            timeScale = 1f;
            captureDeltaTime = 0f;
            frameCount = 0;
        }

        internal static void Add(MonoBehaviour m)
        {
            if (!s_Scripts.Contains(m)) s_Scripts.Add(m);
        }

        internal static void Remove(MonoBehaviour m) => s_Scripts.Remove(m);

        internal static int ScriptCount => s_Scripts.Count;

        internal static void Frame(float step, Action afterUpdate = null, Action endOfFrame = null)
        {
            if (!(step >= 0f) || float.IsInfinity(step)) throw new ArgumentOutOfRangeException(nameof(step));
            frameCount++;
            deltaTime = step;
            unscaledTime += step;
            time += (double)step * timeScale;
            inFrame = true;
            try
            {
                RunStarts();
                Broadcast(Messages.Update);
                afterUpdate?.Invoke();
                RunStarts();
                Broadcast(Messages.LateUpdate);
                Engine.ProcessPendingDestroys();
                RenderLoop.RenderFrame();
                endOfFrame?.Invoke();
                Engine.ProcessPendingDestroys();
            }
            finally
            {
                inFrame = false;
            }
        }

        static void RunStarts()
        {
            foreach (MonoBehaviour m in s_Scripts.ToArray())
            {
                if (m.m_Started || !m.m_Alive || !m.m_OnEnableCalled) continue;
                m.m_Started = true;
                Messages.Send(m, Messages.Start);
            }
        }

        static void Broadcast(string message)
        {
            foreach (MonoBehaviour m in s_Scripts.ToArray())
                if (m.m_Alive && m.m_OnEnableCalled && m.m_Started) Messages.Send(m, message);
        }
    }
}
