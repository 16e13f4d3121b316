using System.Runtime.CompilerServices;

// The Project Validation window's view of the rules (BuildValidator.GetCurrentValidationIssues) for the harnesses.
[assembly: InternalsVisibleTo("arwater-tools")]
[assembly: InternalsVisibleTo("Toolchain.Tests")]
