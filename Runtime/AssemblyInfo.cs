using System.Runtime.CompilerServices;

// The package's own assemblies and tests see its internals; a project sees the components and what they take.
[assembly: InternalsVisibleTo("SailingPlus.ARWater.AR")]
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Editor")]
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Tests.EditMode")]
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Tests.PlayMode")]
// The headless toolchain (Tools~: the preview, the bench and their tests drive the same code).
[assembly: InternalsVisibleTo("arwater-tools")]
[assembly: InternalsVisibleTo("Toolchain.Tests")]
