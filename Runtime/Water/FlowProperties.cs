using UnityEngine;

namespace SailingPlus.ARWater
{
    // The flow parameters the water and caustics materials share (Tools~/DESIGN.md, "Caustics material").
    internal static class FlowProperties
    {
        static readonly int[] s_Textures = { ShaderIDs.FlowMap, ShaderIDs.NormalMap };
        static readonly int[] s_Floats = { ShaderIDs.JumpU, ShaderIDs.JumpV, ShaderIDs.Tiling, ShaderIDs.FlowSpeed, ShaderIDs.FlowStrength, ShaderIDs.FlowOffset, ShaderIDs.NormalStrength };
        static readonly int[] s_Vectors = { ShaderIDs.FlowPhase, ShaderIDs.WaterSize };

        // _FlowPhase from the material's own _FlowSpeed and _JumpU/_JumpV, so the C# side and the shader agree.
        public static Vector4 Phase(double time, float flowSpeed, Vector2 jump) => WaterClock.FlowPhase(time, flowSpeed, jump);

        static Vector2 Jump(Material material) => new Vector2(material.GetFloat(ShaderIDs.JumpU), material.GetFloat(ShaderIDs.JumpV));

        public static Vector4 Phase(double time, Material material)
            => Phase(time, material.GetFloat(ShaderIDs.FlowSpeed), Jump(material));

        // Copies the whole block, phase included, so the caustics move with the water above them.
        public static void Copy(Material source, Material destination)
        {
            for (int i = 0; i < s_Textures.Length; i++) destination.SetTexture(s_Textures[i], source.GetTexture(s_Textures[i]));
            for (int i = 0; i < s_Floats.Length; i++) destination.SetFloat(s_Floats[i], source.GetFloat(s_Floats[i]));
            for (int i = 0; i < s_Vectors.Length; i++) destination.SetVector(s_Vectors[i], source.GetVector(s_Vectors[i]));
        }
    }
}
