using System.Runtime.CompilerServices;

// The sample's internals (the panel's layout, the frame-time statistics, the gesture math) are tested headless by
// the package's toolchain; the sample is in none of the package's Unity test assemblies.
[assembly: InternalsVisibleTo("arwater-tools")]
[assembly: InternalsVisibleTo("Toolchain.Tests")]
