using System;
using System.Collections;
using System.Collections.Generic;
using UnityEngine.Emulation;

namespace UnityEngine.TestTools.Emulation
{
    // Steps a [UnityTest]'s IEnumerator through the emulated player loop, as the Test Framework's runner does:
    // `yield return null` resumes after the next frame's Update, WaitForEndOfFrame after that frame has rendered,
    // a yielded IEnumerator runs nested to its end first.
    static class CoroutineRunner
    {
        internal const float FrameStep = 1f / 30f;
        const int k_MaxFrames = 100000;

        enum Wait { Update, EndOfFrame, Done }

        internal static void Run(IEnumerator routine)
        {
            var stack = new Stack<IEnumerator>();
            stack.Push(routine);
            Wait wait = Advance(stack);
            int frames = 0;
            while (wait != Wait.Done)
            {
                if (++frames > k_MaxFrames) throw new InvalidOperationException("The [UnityTest] ran " + k_MaxFrames + " frames without finishing.");
                // Time.captureDeltaTime, when a test sets it, is the frame time, as in Unity's player loop.
                PlayerLoop.Frame(PlayerLoop.captureDeltaTime > 0f ? PlayerLoop.captureDeltaTime : FrameStep,
                    afterUpdate: () => { if (wait == Wait.Update) wait = Advance(stack); },
                    endOfFrame: () => { if (wait == Wait.EndOfFrame) wait = Advance(stack); });
            }
        }

        static Wait Advance(Stack<IEnumerator> stack)
        {
            while (stack.Count > 0)
            {
                IEnumerator top = stack.Peek();
                if (!top.MoveNext())
                {
                    stack.Pop();
                    continue;
                }
                switch (top.Current)
                {
                    case null:
                        return Wait.Update;
                    case WaitForEndOfFrame _:
                        return Wait.EndOfFrame;
                    case IEnumerator nested:
                        stack.Push(nested);
                        continue;
                    default:
                        throw new NotSupportedException("The emulated test runner cannot wait on a " + top.Current.GetType().Name + ".");
                }
            }
            return Wait.Done;
        }
    }
}
