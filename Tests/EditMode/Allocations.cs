using System;

namespace SailingPlus.ARWater.Tests
{
    static class Allocations
    {
        // Managed bytes this thread allocates while running action, measured on its second run so that
        // first-call costs (JIT, static constructors, call-site setup) are left out. The counter is exact
        // on .NET, where the headless suite runs; Unity's Mono may count less.
        public static long OfSecondRun(Action action)
        {
            action();
            GC.GetAllocatedBytesForCurrentThread();
            long before = GC.GetAllocatedBytesForCurrentThread();
            action();
            return GC.GetAllocatedBytesForCurrentThread() - before;
        }
    }
}
