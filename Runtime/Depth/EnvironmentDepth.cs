using UnityEngine;

namespace SailingPlus.ARWater
{
    // The real world's depth level per camera (ARWaterDepth publishes, the water and caustics read); fixed slots.
    internal static class EnvironmentDepth
    {
        public const int SlotCount = 4;

        // Unity's null check: an owner destroyed without withdrawing no longer counts.
        static readonly EnvironmentDepthSlots<Object, Camera> s_Slots = new EnvironmentDepthSlots<Object, Camera>(SlotCount, owner => owner != null);

        // None for a camera nobody published (Scene view, reflection) or whose publisher was destroyed.
        public static EnvironmentDepthLevel For(Camera camera) => camera == null ? EnvironmentDepthLevel.None : s_Slots.For(camera);

        // False when every slot is taken by another live owner (the camera then renders as None).
        public static bool Publish(Object owner, Camera camera, EnvironmentDepthLevel level)
            => owner != null && camera != null && s_Slots.Publish(owner, camera, level);

        public static void Withdraw(Object owner) => s_Slots.Withdraw(owner);

        // Near 1 the pulled water would test against the camera itself (_EdgeSoftness is Range(0, 0.5)).
        public const float MaxTestBias = 0.5f;

        // The material's _EdgeSoftness where the real world's depth is in the depth buffer, else 0.
        public static float TestBias(EnvironmentDepthLevel level, float edgeSoftness)
        {
            if (level == EnvironmentDepthLevel.None || !Finite.Is(edgeSoftness)) return 0f;
            return Mathf.Clamp(edgeSoftness, 0f, MaxTestBias);
        }
    }
}
