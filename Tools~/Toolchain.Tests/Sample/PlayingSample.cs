using System;
using System.Collections.Generic;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.InputSystem.EnhancedTouch;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.XR.ARFoundation;
using Object = UnityEngine.Object;

namespace SailingPlus.ARWater.Tools.Tests.Sample
{
    // A fresh emulated engine in Play Mode, recording what it logs; Load then plays the sample scene
    // (Samples~/ARWaterDemo) with its URP asset on a supported phone, over a simulated floor 1.4 m under the camera
    // unless asked not to (the AR simulation's other settings are the caller's, made before Load). Disposing it resets
    // the engine to Edit Mode.
    sealed class PlayingSample : IDisposable
    {
        public const float Step = 1f / 30f;

        public readonly List<(LogType type, string message)> Logs = new List<(LogType, string)>();
        public AssetLoader.LoadedScene Scene { get; private set; }
        public SimulatedSurface Floor { get; private set; }

        public PlayingSample()
        {
            Engine.Reset();
            PlayModeEntry.Enter();
            Logging.written += Record;
        }

        public AssetLoader.LoadedScene Load(bool floor = true)
        {
            ARSimulation.supported = true;
            if (floor) Floor = ARSimulation.AddHorizontalSurface("Floor", new Vector3(0f, -1.4f, 0f), new Vector2(20f, 20f));
            AssetLoader loader = EmulatedPackage.NewLoader();
            GraphicsSettings.defaultRenderPipeline = loader.LoadAsset<UniversalRenderPipelineAsset>("Samples~/ARWaterDemo/Settings/ARWaterDemo_URP.asset");
            return Scene = loader.LoadScene("Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity");
        }

        void Record(LogType type, string message, Object context) => Logs.Add((type, message));

        public static void Frames(int count)
        {
            for (int i = 0; i < count; i++) PlayerLoop.Frame(Step);
        }

        // A touch held for two frames, then lifted for two.
        public static void Tap(Vector2 at)
        {
            SimulatedTouchscreen.BeginTouch(0, at);
            Frames(2);
            SimulatedTouchscreen.EndTouch(0, at);
            Frames(2);
        }

        public void Dispose()
        {
            Logging.written -= Record;
            Engine.Reset();
            Engine.isPlaying = false;
        }
    }
}
