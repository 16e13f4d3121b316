using System.Runtime.CompilerServices;

[assembly: InternalsVisibleTo("SailingPlus.ARWater.Editor")]
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Tests.EditMode")]
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Tests.PlayMode")]
[assembly: InternalsVisibleTo("arwater-tools")]
[assembly: InternalsVisibleTo("Toolchain.Tests")]
