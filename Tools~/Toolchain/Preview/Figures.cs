using System;
using System.Collections.Generic;
using UnityEngine;

namespace SailingPlus.ARWater.Tools.Preview
{
    // One still the preview writes: a file name, what it shows, and its settings.
    public sealed class Shot
    {
        public string Name;         // file stem
        public string Title;
        public FrameSettings Settings;

        public override string ToString() => Name;
    }

    // The stills of a preview run, after the paper's figures, and the poses its Discussion names.
    public static class Figures
    {
        // Every still renders the package as it ships (the .shader defaults and the components' defaults); a shot
        // only chooses the pose and which effects are on, as WaterSurface's toggles would.
        // The ripples still and animation: the white boat ("boat 1") sails at 0.35 m/s (faster than the 0.25 m/s waves: a V wake) to its place, arriving at 2.5 s,
        // and a tap drops a ring near the water's front edge at 0.8 s (10 mm). The still is at 1.6 s: the ring in the
        // middle of the water, the boat sailing in with its wake; the animation runs to the boat's arrival, the ring
        // meeting the edges.
        public const double RipplesTime = 2.5;
        public const double RipplesStillTime = 1.6;

        public static void Ripples(FrameSettings s)
        {
            s.Time = Math.Max(s.Time, RipplesStillTime);
            s.Ripples = RippleHistory(RipplesTime);
        }

        // The boat reaches its place at `arrives` and sails on.
        public static RippleHistory RippleHistory(double arrives)
        {
            var history = new RippleHistory { Boat = "boat 1", Velocity = Quaternion.Euler(0f, 35f, 0f) * new Vector3(0f, 0f, 0.35f), Arrives = arrives };
            history.Drops.Add((0.8, new Vector3(0.15f, 0f, -0.3f), 10f));
            return history;
        }

        public static IReadOnlyList<Shot> Stills(FrameSettings template)
        {
            var shots = new List<Shot>();

            Shot Add(string name, string title, Action<FrameSettings> setup)
            {
                var s = template.Clone();
                setup(s);
                var shot = new Shot { Name = name, Title = title, Settings = s };
                shots.Add(shot);
                return shot;
            }

            Add("fig19_all_effects", "Figure 19: reflection, refraction and caustics together", s => { });
            Add("fig10_planar_reflection", "Figure 10: planar reflection of the boats, the cube and the capsule", s =>
            {
                s.Effects.Refraction = false;
                s.Effects.Caustics = false;
            });
            Add("fig13_reflection_ar", "Figure 13: reflection only, no water texture (flat mirror), the room on the background plane", s =>
            {
                s.Effects.Distortion = false;
                s.Effects.Refraction = false;
                s.Effects.Caustics = false;
            });
            Add("fig15_refraction", "Figure 15: refraction only, the hand under the water, close", s =>
            {
                s.Pose = CameraPath.Close;
                s.Effects.Reflection = ReflectionMode.Off;
                s.Effects.Caustics = false;
            });
            Add("fig18_caustics", "Figure 18: caustics, lit by the water on what it shows (refraction and caustics, close, the hand under the water)", s =>
            {
                s.Pose = CameraPath.Close;
                s.Effects.Reflection = ReflectionMode.Off;
                s.Effects.VirtualObjects = false;
            });
            Add("caustics_plane", "The paper's caustics plane alone (additive, the baked caustic map), no water", s =>
            {
                s.Effects.Water = false;
                s.Effects.VirtualObjects = false;
                s.Effects.CausticsTarget = CausticsTarget.Plane;
            });
            Add("caustics_plane_sunmap", "The paper's caustics plane alone in its sun-map mode (additive), no water", s =>
            {
                s.Effects.Water = false;
                s.Effects.VirtualObjects = false;
                s.Effects.CausticsTarget = CausticsTarget.Plane;
                s.Caustics["_CausticsMode"] = new[] { 1f };
            });
            Add("fig20_base_shader", "Figure 20: the base water shader (no distortion, refraction, reflection or caustics)", s =>
            {
                s.Effects.Distortion = false;
                s.Effects.Refraction = false;
                s.Effects.Reflection = ReflectionMode.Off;
                s.Effects.Caustics = false;
            });
            Add("low_tier_analytic_reflection", "Low tier: analytic background reflection (no second camera, no caustics)", s =>
            {
                s.Effects.Reflection = ReflectionMode.Analytic;
                s.Effects.Caustics = false;
            });
            Add("ripples", "Ripples (WaterRipples): the ring of a tap and the white boat sailing in with its wake, every effect on", Ripples);
            Add("edit_mode", "Edit Mode (the Scene and Game views outside Play Mode): the prefab as placed, every effect, the analytic reflection in place of the planar one", s => s.EditMode = true);
            Add("pose_close", "Close to the water (every effect)", s => s.Pose = CameraPath.Close);
            Add("pose_far", "Far from the water (every effect)", s => s.Pose = CameraPath.Far);
            Add("pose_down", "Looking down (every effect): the reflected background shows what lies under the camera", s => s.Pose = CameraPath.Down);
            return shots;
        }
    }
}
