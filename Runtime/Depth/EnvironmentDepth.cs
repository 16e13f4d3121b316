using UnityEngine;

namespace SailingPlus.ARWater
{
    // The real world's depth per camera and who publishes it. ARWaterDepth (AR assembly) publishes its camera's level
    // every frame; the water and the caustics read it before each camera renders, without depending on AR Foundation.
    // A few cameras at most (one AR camera in practice): fixed slots, no allocation.
    internal static class EnvironmentDepth
    {
        public const int SlotCount = 4;

        // Unity's null check: an owner destroyed without withdrawing no longer counts.
        static readonly EnvironmentDepthSlots<Object, Camera> s_Slots = new EnvironmentDepthSlots<Object, Camera>(SlotCount, owner => owner != null);

        // The level a camera renders with; None for a camera nobody published (Scene view, reflection cameras) and
        // for one whose publisher was destroyed without withdrawing.
        public static EnvironmentDepthLevel For(Camera camera) => camera == null ? EnvironmentDepthLevel.None : s_Slots.For(camera);

        // One entry per owner: publishing again replaces the owner's camera and level. False when every slot is
        // taken by another live owner (then the camera renders as None).
        public static bool Publish(Object owner, Camera camera, EnvironmentDepthLevel level)
            => owner != null && camera != null && s_Slots.Publish(owner, camera, level);

        public static void Withdraw(Object owner) => s_Slots.Withdraw(owner);

        // The largest depth-test pull, a fraction of the distance (Water.shader's _EdgeSoftness is Range(0, 0.5)): the
        // pulled water tests its depth at (1 - bias) of its own, so near 1 it would test against the camera itself.
        public const float MaxTestBias = 0.5f;

        // _DepthTestBias for a camera at this level: the material's _EdgeSoftness (a fraction of the distance, in
        // [0, MaxTestBias]) where the real world's depth is in the depth buffer, else 0 (the water's own depth, exactly).
        public static float TestBias(EnvironmentDepthLevel level, float edgeSoftness)
        {
            if (level == EnvironmentDepthLevel.None || !Finite.Is(edgeSoftness)) return 0f;
            return Mathf.Clamp(edgeSoftness, 0f, MaxTestBias);
        }
    }
}
