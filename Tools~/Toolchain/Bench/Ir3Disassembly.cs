using System;
using System.Collections.Generic;

namespace SailingPlus.ARWater.Tools.Bench
{
    // Reads the ir3 disassembly stats.sh --disasm prints (stderr): how much of a fragment shader's arithmetic runs at
    // half precision. Only the per-pixel main program counts: the preamble (shps .. shpe) runs once per draw.
    public static class Ir3Disassembly
    {
        // ir3's ALU categories 2 (one and two sources), 3 (three sources) and 4 (SFU), by mnemonic before the type
        // suffix; bary.f (varying interpolation, category 2) is left out: it is not the shader's own math.
        static readonly HashSet<string> s_Alu = new HashSet<string>(StringComparer.Ordinal)
        {
            "add", "mul", "min", "max", "absneg", "floor", "ceil", "rndne", "rndaz", "trunc", "sign", "cmps", "cmpv", "and", "or",
            "not", "xor", "shl", "shr", "ashr", "mull", "mul24", "mgen", "getbit", "setrm", "cbits", "clz", "bfrev", "sad", "mad",
            "sel", "rcp", "rsq", "hrsq", "sqrt", "log2", "hlog2", "exp2", "hexp2", "sin", "cos",
        };

        // ALU instructions of the main program, and those writing a half register (hr..: fp16 or int16 math).
        public static (int alu, int half) CountAlu(string disassembly)
        {
            int alu = 0, half = 0;
            bool preamble = false;
            foreach (string raw in (disassembly ?? "").Split('\n'))
            {
                string line = StripFlags(raw.Trim());
                int space = line.IndexOf(' ');
                string op = space < 0 ? line : line.Substring(0, space);
                if (op == "shps") { preamble = true; continue; }
                if (op == "shpe") { preamble = false; continue; }
                if (preamble || space < 0) continue;
                int dot = op.IndexOf('.');
                if (!s_Alu.Contains(dot < 0 ? op : op.Substring(0, dot))) continue;
                alu++;
                string destination = StripFlags(line.Substring(space + 1).TrimStart());
                if (destination.StartsWith("hr", StringComparison.Ordinal)) half++;
            }
            return (alu, half);
        }

        // "(ss)(rpt2)add.f ..." -> "add.f ...": the sync, repeat and nop flags before an instruction or operand.
        static string StripFlags(string s)
        {
            while (s.StartsWith("(", StringComparison.Ordinal))
            {
                int close = s.IndexOf(')');
                if (close < 0) break;
                s = s.Substring(close + 1).TrimStart();
            }
            return s;
        }
    }
}
