#ifndef SAILINGPLUS_ARWATER_RIPPLES_STEP_INCLUDED
#define SAILINGPLUS_ARWATER_RIPPLES_STEP_INCLUDED

// One leapfrog step of the damped 2D wave equation for one cell (Runtime/Ripples/RippleSimulation.cs has the same
// equations, its comment the derivation and the stability limit). Float throughout: the differences of neighbouring
// heights are small against the heights, and half would lose them.

// h, previous: this cell's height now and a step ago; neighbours: left, right, down, up now; k: (kx, kz), the
// Laplacian's weights (c dt / dx)^2 and (c dt / dz)^2; a: the cell's damping per step. Returns the next height.
float ARWaterRippleStep(float h, float previous, float4 neighbours, float2 k, float a)
{
    float laplacian = k.x * (neighbours.x + neighbours.y - 2.0 * h) + k.y * (neighbours.z + neighbours.w - 2.0 * h);
    return h + ((1.0 - 0.5 * a) * (h - previous) + laplacian) / (1.0 + 0.5 * a);
}

// Whether a cell lies on the grid's outer ring (the edge loss applies there). cell: integer cell, size: cells.
bool ARWaterRippleIsEdge(int2 cell, int2 size)
{
    return cell.x <= 0 || cell.y <= 0 || cell.x >= size.x - 1 || cell.y >= size.y - 1;
}

// The slope of the heights per cell of each axis (central differences); neighbours as for ARWaterRippleStep.
float2 ARWaterRippleGradient(float4 neighbours)
{
    return 0.5 * float2(neighbours.y - neighbours.x, neighbours.w - neighbours.z);
}

#endif // SAILINGPLUS_ARWATER_RIPPLES_STEP_INCLUDED
