#ifndef SAILINGPLUS_ARWATER_RIPPLES_SOURCES_INCLUDED
#define SAILINGPLUS_ARWATER_RIPPLES_SOURCES_INCLUDED

// A ripple source's footprint (RippleSimulation.SourceWeight): a smooth bump, 1 at its centre and 0 from its radius
// out, with a cos^2 falloff that has no kink for the wave equation's Laplacian to ring on.

#define ARWATER_RIPPLE_PI 3.14159265358979

// cell: the cell (integer coordinates as float); centre and radius in cells.
float ARWaterRippleSourceWeight(float2 cell, float2 centre, float radius)
{
    float d = length(cell - centre) / max(radius, 1e-3);
    return 0.5 + 0.5 * cos(ARWATER_RIPPLE_PI * min(d, 1.0));
}

#endif // SAILINGPLUS_ARWATER_RIPPLES_SOURCES_INCLUDED
