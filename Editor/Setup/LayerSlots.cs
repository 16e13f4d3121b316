namespace SailingPlus.ARWater.Editor
{
    // Where to put the background plane's layer in the Tag Manager's 32 layer names.
    internal static class LayerSlots
    {
        public const string BackgroundLayerName = LayerRules.BackgroundLayerName;

        // Layers 0..7 are Unity's built-in ones; users name 8..31.
        public const int FirstUserLayer = 8;

        // The layer already named `name`, else the first unnamed user layer, else -1 (all 24 are taken).
        public static int Choose(string[] layerNames, string name)
        {
            for (int i = 0; i < layerNames.Length && i < 32; i++)
                if (layerNames[i] == name) return i;
            for (int i = FirstUserLayer; i < layerNames.Length && i < 32; i++)
                if (string.IsNullOrEmpty(layerNames[i])) return i;
            return -1;
        }
    }
}
