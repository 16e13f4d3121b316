// Stand-in of Core RP 17's GlobalSamplers.hlsl: the point-clamp sampler URP's depth texture is read with.
#ifndef UNITY_CORE_SAMPLERS_INCLUDED
#define UNITY_CORE_SAMPLERS_INCLUDED

SAMPLER(sampler_PointClamp);

#endif // UNITY_CORE_SAMPLERS_INCLUDED
