using System;
using UnityEngine;

namespace SailingPlus.ARWater
{
    // Which of the water shader's local keywords are on (Tools~/DESIGN.md, "Water material").
    internal readonly struct WaterKeywords : IEquatable<WaterKeywords>
    {
        public readonly bool distortion;
        public readonly bool refraction;
        public readonly bool refractionFeed;
        public readonly ReflectionMode reflection;
        // The depth tier: the real world's depth is in URP's depth texture for this camera.
        public readonly bool depth;
        // The refraction's leak test: it samples URP's opaque texture and the camera has URP's depth texture.
        public readonly bool refractionDepth;
        // The water's own caustics (CausticsTarget.Water).
        public readonly bool caustics;

        public WaterKeywords(bool distortion, bool refraction, bool refractionFeed, ReflectionMode reflection, bool depth = false,
            bool refractionDepth = false, bool caustics = false)
        {
            this.distortion = distortion;
            this.refraction = refraction;
            this.refractionFeed = refractionFeed;
            this.reflection = reflection;
            this.depth = depth;
            this.refractionDepth = refractionDepth && refraction && !refractionFeed;
            this.caustics = caustics;
        }

        // Refraction follows the camera's source, the depth tier and leak test URP's depth texture, the caustics the
        // refraction.
        public static WaterKeywords For(WaterEffects effects, RefractionSource source, EnvironmentDepthLevel environmentDepth = EnvironmentDepthLevel.None,
            bool depthTexture = false, CausticsTarget causticsTarget = CausticsTarget.Water)
        {
            bool refraction = effects.refraction && source != RefractionSource.None;
            bool feed = refraction && source == RefractionSource.CameraFeed;
            return new WaterKeywords(effects.distortion, refraction, feed, effects.reflection,
                environmentDepth == EnvironmentDepthLevel.DepthTexture, depthTexture,
                effects.caustics && causticsTarget == CausticsTarget.Water && refraction);
        }

        public bool IsEnabled(string keyword)
        {
            switch (keyword)
            {
                case ShaderIDs.KeywordDistortion: return distortion;
                case ShaderIDs.KeywordRefraction: return refraction;
                case ShaderIDs.KeywordRefractionFeed: return refractionFeed;
                case ShaderIDs.KeywordReflectionOff: return reflection == ReflectionMode.Off;
                case ShaderIDs.KeywordReflectionPlanar: return reflection == ReflectionMode.Planar;
                case ShaderIDs.KeywordReflectionAnalytic: return reflection == ReflectionMode.Analytic;
                case ShaderIDs.KeywordDepth: return depth;
                case ShaderIDs.KeywordRefractionDepth: return refractionDepth;
                case ShaderIDs.KeywordCaustics: return caustics;
                default: return false;
            }
        }

        // Every keyword this struct drives, in a fixed order.
        public static readonly string[] All =
        {
            ShaderIDs.KeywordDistortion,
            ShaderIDs.KeywordRefraction,
            ShaderIDs.KeywordRefractionFeed,
            ShaderIDs.KeywordReflectionOff,
            ShaderIDs.KeywordReflectionPlanar,
            ShaderIDs.KeywordReflectionAnalytic,
            ShaderIDs.KeywordDepth,
            ShaderIDs.KeywordRefractionDepth,
            ShaderIDs.KeywordCaustics,
        };

        public void ApplyTo(Material material)
        {
            for (int i = 0; i < All.Length; i++)
            {
                if (IsEnabled(All[i])) material.EnableKeyword(All[i]);
                else material.DisableKeyword(All[i]);
            }
        }

        public bool Equals(WaterKeywords other)
            => distortion == other.distortion && refraction == other.refraction && refractionFeed == other.refractionFeed && reflection == other.reflection
               && depth == other.depth && refractionDepth == other.refractionDepth && caustics == other.caustics;

        public override bool Equals(object obj) => obj is WaterKeywords other && Equals(other);

        public override int GetHashCode() => (distortion ? 1 : 0) | (refraction ? 2 : 0) | (refractionFeed ? 4 : 0) | (depth ? 8 : 0) | ((int)reflection << 4) | (refractionDepth ? 64 : 0) | (caustics ? 128 : 0);

        public static bool operator ==(WaterKeywords a, WaterKeywords b) => a.Equals(b);

        public static bool operator !=(WaterKeywords a, WaterKeywords b) => !a.Equals(b);
    }
}
