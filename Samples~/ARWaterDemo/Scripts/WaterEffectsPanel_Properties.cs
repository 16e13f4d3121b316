using UnityEngine;

namespace SailingPlus.ARWater.Samples.ARWaterDemo
{
    public sealed partial class WaterEffectsPanel
    {
        // The panel's rows, top to bottom.
        public enum Setting { Quality, Distortion, Refraction, Reflection, Caustics }

        [SerializeField, Tooltip("The water whose quality tier and effects the panel switches.")]
        WaterSurface _water = default;

        [SerializeField, Tooltip("Show the rows when the scene starts (otherwise only the header, which opens them).")]
        bool _startExpanded = true;

        [SerializeField, Range(0.02f, 0.06f), Tooltip("Text height as a fraction of the shorter screen side.")]
        float _textSize = 0.028f;

        public WaterSurface water { get => _water; set => _water = value; }
        public bool startExpanded { get => _startExpanded; set => _startExpanded = value; }
        public float textSize { get => _textSize; set => _textSize = value; }

        // Whether the rows are shown (the header button toggles it).
        public bool isExpanded { get => _expanded; set => _expanded = value; }
    }
}
