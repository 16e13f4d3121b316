// Stand-in of URP 17's UnityInput.hlsl: the engine-set uniforms the package's shaders read.
// Simplification, so a headless renderer can fill them by reflection: per-draw data sits in one cbuffer
// UnityPerDraw (as in URP), and the per-camera values, which URP declares as loose globals, sit in one
// cbuffer UnityPerCamera. Matrices use HLSL's default packing: in memory each column of the matrix is
// contiguous, the order of UnityEngine.Matrix4x4's fields (m00, m10, m20, m30, m01, ...).
#ifndef UNIVERSAL_SHADER_VARIABLES_INCLUDED
#define UNIVERSAL_SHADER_VARIABLES_INCLUDED

CBUFFER_START(UnityPerDraw)
float4x4 unity_ObjectToWorld;
float4x4 unity_WorldToObject;
real4 unity_WorldTransformParams;
CBUFFER_END

CBUFFER_START(UnityPerCamera)
float4x4 unity_MatrixV;
float4x4 unity_MatrixVP;
float4 _ProjectionParams;
float4 _ZBufferParams;
float4 _ScreenParams;
float4 _Time;
float3 _WorldSpaceCameraPos;
CBUFFER_END

#endif // UNIVERSAL_SHADER_VARIABLES_INCLUDED
