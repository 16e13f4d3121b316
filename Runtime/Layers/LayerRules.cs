namespace SailingPlus.ARWater
{
    // Culling masks of the two cameras. Layers are 0..31; -1 means "no layer".
    internal static class LayerRules
    {
        // The layer name the background plane prefers where a project defines it (the setup checker's fix makes it).
        public const string BackgroundLayerName = "AR Water Background";

        public const int NoLayer = -1;

        public static bool IsLayer(int layer) => layer >= 0 && layer < 32;

        public static int Bit(int layer) => IsLayer(layer) ? 1 << layer : 0;

        public static bool Contains(int mask, int layer) => (mask & Bit(layer)) != 0;

        // The main camera never draws the background plane: it only exists to be reflected.
        public static int MainCameraMask(int mask, int backgroundLayer) => mask & ~Bit(backgroundLayer);

        // The reflection draws the reflected layers and the background plane, never the water itself
        // (the water would be its own near plane and fill the reflection).
        public static int ReflectionMask(int reflectedLayers, int backgroundLayer, int waterLayer)
            => (reflectedLayers | Bit(backgroundLayer)) & ~Bit(waterLayer);
    }
}
