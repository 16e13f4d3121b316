using System.Runtime.CompilerServices;

// The setup checker, the menu and the assets are the package's own; its tests and the headless toolchain's see them.
[assembly: InternalsVisibleTo("SailingPlus.ARWater.Tests.EditMode")]
[assembly: InternalsVisibleTo("Toolchain.Tests")]
