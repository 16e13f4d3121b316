using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using SailingPlus.ARWater.Tools.Emulation;

namespace SailingPlus.ARWater.Tools.Tests.Unity
{
    // Samples~/ARWaterDemo/Scenes/ARWaterDemo.unity, hand-written Unity YAML: the objects an AR scene needs,
    // identified by script GUID, wired to each other, in a hierarchy Unity can rebuild. Whether Unity opens it
    // without errors is only confirmed in Unity.
    public class SampleSceneTests
    {
        static SampleScene Load() => SampleScene.Load();

        static string ScriptOf(UnityYamlObject o) => o.TypeName == "MonoBehaviour" ? o["m_Script"].Guid : null;

        [Test]
        public void TheSceneStartsWithTheFourSettingsObjectsAndEndsWithItsRoots()
        {
            UnityYamlFile scene = Load().Scene;
            Assert.That(scene.Objects.Take(4).Select(o => (o.ClassId, o.FileId, o.TypeName)), Is.EqualTo(new[]
            {
                (29, 1L, "OcclusionCullingSettings"), (104, 2L, "RenderSettings"), (157, 3L, "LightmapSettings"), (196, 4L, "NavMeshSettings"),
            }));
            UnityYamlObject roots = scene.Objects.Last();
            Assert.That((roots.ClassId, roots.FileId, roots.TypeName), Is.EqualTo((1660057539, 9223372036854775807L, "SceneRoots")));
            // Unity 6 writes the objects sorted by fileID.
            List<long> ids = scene.Objects.Select(o => o.FileId).ToList();
            Assert.That(ids, Is.EqualTo(ids.OrderBy(i => i)));

            // The roots: every transform without a father and every prefab instance without a parent, nothing else.
            var expected = scene.OfType("Transform").Where(t => !t.Stripped && t["m_Father"].FileId == 0).Select(t => t.FileId)
                .Concat(scene.OfType("PrefabInstance").Where(p => p["m_Modification"]["m_TransformParent"].FileId == 0).Select(p => p.FileId));
            Assert.That(roots["m_Roots"].Items.Select(r => r.FileId), Is.EquivalentTo(expected));
            Assert.That(roots["m_Roots"].Items, Has.Count.EqualTo(5), "light, AR session, XR origin, water, sample scripts");
        }

        [Test]
        public void EveryGameObjectOwnsItsComponentsAndTheHierarchyIsConsistent()
        {
            UnityYamlFile scene = Load().Scene;
            foreach (UnityYamlObject go in scene.OfType("GameObject").Where(g => !g.Stripped))
            {
                List<YamlNode> components = go["m_Component"].Items.ToList();
                Assert.That(scene[components[0]["component"].FileId].ClassId, Is.EqualTo(4), go + ": the Transform comes first");
                foreach (YamlNode c in components)
                    Assert.That(scene[c["component"].FileId]["m_GameObject"].FileId, Is.EqualTo(go.FileId), go + " lists a component it does not own");
                Assert.That(go["serializedVersion"].Int, Is.EqualTo(6));
            }
            foreach (UnityYamlObject component in scene.Objects.Where(o => !o.Stripped && o.Body.Has("m_GameObject") && o.ClassId != 1))
            {
                UnityYamlObject owner = scene[component["m_GameObject"].FileId];
                if (owner.Stripped)
                {
                    // A component added to a prefab instance's object: the instance lists it (as Unity saves it).
                    var added = scene[owner["m_PrefabInstance"].FileId]["m_Modification"]["m_AddedComponents"].Items;
                    Assert.That(added.Select(c => c["addedObject"].FileId), Does.Contain(component.FileId), component + " is not among its prefab instance's added components");
                    Assert.That(added.Single(c => c["addedObject"].FileId == component.FileId)["targetCorrespondingSourceObject"].FileId,
                        Is.EqualTo(owner["m_CorrespondingSourceObject"].FileId), component + " is added to another object of the prefab");
                    continue;
                }
                Assert.That(owner["m_Component"].Items.Select(c => c["component"].FileId), Does.Contain(component.FileId), component + " is not listed by its GameObject");
            }
            foreach (UnityYamlObject t in scene.OfType("Transform").Where(t => !t.Stripped))
            {
                foreach (YamlNode child in t["m_Children"].Items)
                {
                    UnityYamlObject c = scene[child.FileId];
                    if (c.Stripped)
                    {
                        // A prefab instance under a scene object names the object as its parent.
                        Assert.That(scene[c["m_PrefabInstance"].FileId]["m_Modification"]["m_TransformParent"].FileId, Is.EqualTo(t.FileId));
                    }
                    else
                    {
                        Assert.That(c["m_Father"].FileId, Is.EqualTo(t.FileId), c + " does not name its father");
                    }
                }
                long father = t["m_Father"].FileId;
                if (father != 0) Assert.That(scene[father]["m_Children"].Items.Select(i => i.FileId), Does.Contain(t.FileId), t + " is not its father's child");
            }
        }

        [Test]
        public void TheARObjectsAreThereWithTheirComponents()
        {
            SampleScene s = Load();
            UnityYamlObject session = s.GameObjectOf(s.Component(SampleScene.Scripts.ARSession));
            Assert.That(session["m_Name"].Text, Is.EqualTo("AR Session"));
            Assert.That(s.ComponentsOf(session).Select(ScriptOf), Does.Contain(SampleScene.Scripts.ARInputManager));

            UnityYamlObject originComponent = s.Component(SampleScene.Scripts.XROrigin);
            UnityYamlObject origin = s.GameObjectOf(originComponent);
            Assert.That(s.ComponentsOf(origin).Select(ScriptOf), Is.SupersetOf(new[] { SampleScene.Scripts.ARPlaneManager, SampleScene.Scripts.ARRaycastManager }));
            Assert.That(originComponent["m_OriginBaseGameObject"].FileId, Is.EqualTo(origin.FileId));

            // XR Origin > Camera Offset > Main Camera.
            UnityYamlObject offset = s.Scene[originComponent["m_CameraFloorOffsetObject"].FileId];
            Assert.That(offset["m_Name"].Text, Is.EqualTo("Camera Offset"));
            Assert.That(s.TransformOf(offset)["m_Father"].FileId, Is.EqualTo(s.TransformOf(origin).FileId));
            UnityYamlObject camera = s.MainCamera;
            Assert.That(camera.ClassId, Is.EqualTo(20));
            UnityYamlObject cameraObject = s.Scene[camera["m_GameObject"].FileId];
            Assert.That(s.TransformOf(cameraObject)["m_Father"].FileId, Is.EqualTo(s.TransformOf(offset).FileId));
            Assert.That(cameraObject["m_TagString"].Text, Is.EqualTo("MainCamera"));
            Assert.That(s.ComponentsOf(cameraObject).Select(ScriptOf).Where(g => g != null), Is.EquivalentTo(new[]
            {
                SampleScene.Scripts.ARCameraManager, SampleScene.Scripts.ARCameraBackground, SampleScene.Scripts.TrackedPoseDriver,
                SampleScene.Scripts.CameraData, SampleScene.Scripts.ARCameraFeed, SampleScene.Scripts.ARLightEstimation,
                SampleScene.Scripts.AROcclusionManager, SampleScene.Scripts.ARWaterDepth,
            }));
            Assert.That(s.ComponentsOf(cameraObject).Select(c => c.TypeName), Does.Contain("AudioListener"));
            Assert.That(camera["m_ClearFlags"].Int, Is.EqualTo(2), "solid colour: the AR background draws over it");
            Assert.That(camera["near clip plane"].Float, Is.EqualTo(0.1f));

            // Horizontal planes only: the water needs a level surface.
            Assert.That(s.Component(SampleScene.Scripts.ARPlaneManager)["m_DetectionMode"].Int, Is.EqualTo(1), "PlaneDetectionMode.Horizontal");

            UnityYamlObject light = s.Scene.OfType("Light").Single();
            Assert.That(light["m_Type"].Int, Is.EqualTo(1), "directional");
            Assert.That(s.ComponentsOf(s.Scene[light["m_GameObject"].FileId]).Select(ScriptOf), Does.Contain(SampleScene.Scripts.LightData));
        }

        [Test]
        public void TheLightEstimationDrivesTheScenesLightFromTheCameraManagersHdrEstimate()
        {
            SampleScene s = Load();
            UnityYamlObject estimation = s.OnMainCamera(SampleScene.Scripts.ARLightEstimation);
            Assert.That(estimation, Is.Not.Null, "on the AR camera");
            Assert.That(estimation["m_Enabled"].Int, Is.EqualTo(1));
            UnityYamlObject manager = s.OnMainCamera(SampleScene.Scripts.ARCameraManager);
            Assert.That(estimation["_cameraManager"].FileId, Is.EqualTo(manager.FileId), "reads the AR camera's frames");
            UnityYamlObject light = s.Scene.OfType("Light").Single();
            Assert.That(estimation["_targetLight"].FileId, Is.EqualTo(light.FileId), "drives the scene's Directional Light");
            Assert.That(light["m_Type"].Int, Is.EqualTo(1));

            // ARCore's Environmental HDR: main light direction and intensity, ambient spherical harmonics, as the
            // flags enum serializes (an int). The legacy m_LightEstimationMode must stay -1: ARCameraManager's
            // OnAfterDeserialize otherwise converts it and overwrites m_LightEstimation.
            Assert.That(manager["m_LightEstimation"].Int, Is.EqualTo((int)SailingPlus.ARWater.AR.EstimatedLight.EnvironmentalHdr));
            Assert.That(manager["m_LightEstimation"].Int, Is.EqualTo(4 | 8 | 16));
            Assert.That(manager["m_LightEstimationMode"].Int, Is.EqualTo(-1));

            // Every serialized field of ARLightEstimation_Properties.cs, in order, with its default.
            string properties = File.ReadAllText(AssetGuids.Full("Runtime/AR/ARLightEstimation_Properties.cs"));
            var fields = Regex.Matches(properties, @"\]\s*\r?\n\s*\w+\s+(_\w+)\s*=\s*([^;]+);").Select(m => (name: m.Groups[1].Value, init: m.Groups[2].Value.Trim())).ToList();
            Assert.That(fields, Has.Count.EqualTo(8));
            Assert.That(estimation.Body.Keys.Where(k => k.StartsWith("_", StringComparison.Ordinal)), Is.EqualTo(fields.Select(f => f.name)));
            foreach (var (name, init) in fields.Where(f => f.init != "null"))
                Assert.That(estimation[name].Text, Is.EqualTo(init == "true" ? "1" : init == "false" ? "0" : init.TrimEnd('f')), name);
        }

        // The depth tier: AR Foundation's occlusion requests the phone's depth (where it has one) and ARWaterDepth reads
        // whether it reaches URP's depth texture. Field names and values as AROcclusionManager 6.0.8 serializes them.
        [Test]
        public void TheOcclusionManagerRequestsEnvironmentDepthForTheDepthTier()
        {
            SampleScene s = Load();
            UnityYamlObject occlusion = s.OnMainCamera(SampleScene.Scripts.AROcclusionManager);
            Assert.That(occlusion, Is.Not.Null, "on the AR camera, where ARCameraBackground reads it");
            Assert.That(occlusion["m_Enabled"].Int, Is.EqualTo(1));
            Assert.That(occlusion["m_EnvironmentDepthMode"].Int, Is.EqualTo(1), "EnvironmentDepthMode.Fastest");
            Assert.That(occlusion["m_OcclusionPreferenceMode"].Int, Is.EqualTo(0), "OcclusionPreferenceMode.PreferEnvironmentOcclusion");
            Assert.That(occlusion["m_HumanSegmentationStencilMode"].Int, Is.EqualTo(0), "no human segmentation (ARCore has none)");
            Assert.That(occlusion["m_HumanSegmentationDepthMode"].Int, Is.EqualTo(0));
            Assert.That(occlusion["m_EnvironmentDepthTemporalSmoothing"].Int, Is.EqualTo(1));

            UnityYamlObject depth = s.OnMainCamera(SampleScene.Scripts.ARWaterDepth);
            Assert.That(depth, Is.Not.Null);
            Assert.That(depth["m_Enabled"].Int, Is.EqualTo(1));
            Assert.That(depth["_occlusionManager"].FileId, Is.EqualTo(occlusion.FileId));
            Assert.That(depth.Body.Keys.Where(k => k.StartsWith("_", StringComparison.Ordinal)), Is.EqualTo(new[] { "_occlusionManager" }),
                "every serialized field of ARWaterDepth_Properties.cs");

            // The camera takes the pipeline's Depth Texture (on in the sample's URP asset) and renders without MSAA there.
            UnityYamlObject data = s.OnMainCamera(SampleScene.Scripts.CameraData);
            Assert.That(data["m_RequiresDepthTextureOption"].Int, Is.EqualTo(2), "CameraOverrideOption.UsePipelineSettings");
            Assert.That(data["m_RendererIndex"].Int, Is.EqualTo(0), "the main renderer, which copies depth After Opaques");
        }

        [Test]
        public void TheCameraDrivesItsPoseFromTheDeviceThroughTheInputSystem()
        {
            // As AR Foundation 6.0's GameObject > XR > XR Origin (Mobile AR) and its samples serialize it:
            // actions of their own (no action asset), bound to the XR HMD and the handheld AR device.
            UnityYamlObject driver = Load().OnMainCamera(SampleScene.Scripts.TrackedPoseDriver);
            Assert.That(driver["m_TrackingType"].Int, Is.EqualTo(0), "rotation and position");
            Assert.That(driver["m_UpdateType"].Int, Is.EqualTo(0), "update and before render");
            foreach (var (field, name, control, paths) in new[]
            {
                ("m_PositionInput", "Position", "Vector3", new[] { "<XRHMD>/centerEyePosition", "<HandheldARInputDevice>/devicePosition" }),
                ("m_RotationInput", "Rotation", "Quaternion", new[] { "<XRHMD>/centerEyeRotation", "<HandheldARInputDevice>/deviceRotation" }),
                ("m_TrackingStateInput", "Tracking State", "Integer", new[] { "<XRHMD>/trackingState" }),
            })
            {
                YamlNode input = driver[field];
                Assert.That(input["m_UseReference"].Int, Is.EqualTo(0), field);
                Assert.That(input["m_Reference"].IsNullReference, Is.True, field);
                YamlNode action = input["m_Action"];
                Assert.That(action["m_Name"].Text, Is.EqualTo(name));
                Assert.That(action["m_ExpectedControlType"].Text, Is.EqualTo(control));
                Assert.That(action["m_SingletonActionBindings"].Items.Select(b => b["m_Path"].Text), Is.EqualTo(paths), field);
                Assert.That(action["m_SingletonActionBindings"].Items.Select(b => b["m_Action"].Text), Is.All.EqualTo(name), field);
                foreach (YamlNode b in action["m_SingletonActionBindings"].Items.Where(b => b["m_Id"].Text.Length > 0))
                    Assert.That(Guid.TryParse(b["m_Id"].Text, out _), Is.True, b["m_Id"].Text);
            }
        }

        [Test]
        public void TheCameraRendersWithRendererZeroAndNeverDrawsTheBackgroundPlane()
        {
            SampleScene s = Load();
            UnityYamlObject data = s.OnMainCamera(SampleScene.Scripts.CameraData);
            Assert.That(data["m_RendererIndex"].Int, Is.EqualTo(0));
            Assert.That(data["m_RequiresOpaqueTextureOption"].Int, Is.EqualTo(2), "CameraOverrideOption.UsePipelineSettings");
            Assert.That(data["m_CameraType"].Int, Is.EqualTo(0), "Base");

            UnityYamlObject background = s.PrefabGameObjectOf(s.PrefabComponent(SampleScene.Scripts.BackgroundPlane));
            int layer = s.IntValue(background, "m_Layer");
            long mask = s.MainCamera["m_CullingMask"]["m_Bits"].Long;
            Assert.That(mask & (1L << layer), Is.EqualTo(0), "the AR camera must not draw the background plane's layer " + layer);
            Assert.That(mask | (1L << layer), Is.EqualTo(0xFFFFFFFFL), "and draws everything else");
            Assert.That(s.OnMainCamera(SampleScene.Scripts.ARCameraFeed)["_scale"].Float, Is.EqualTo(0.5f));
        }

        [Test]
        public void TheSampleScriptsAreWiredToTheWaterAndTheAROrigin()
        {
            SampleScene s = Load();
            UnityYamlObject waterTransform = s.Stripped(s.PrefabRootTransform);
            Assert.That(waterTransform.ClassId, Is.EqualTo(4));

            UnityYamlObject tap = s.Component(SampleScene.Scripts.TapToPlace);
            Assert.That(tap["_target"].FileId, Is.EqualTo(waterTransform.FileId), "TapToPlace moves the water");
            Assert.That(tap["_raycastManager"].FileId, Is.EqualTo(s.Component(SampleScene.Scripts.ARRaycastManager).FileId));
            Assert.That(tap["_planeManager"].FileId, Is.EqualTo(s.Component(SampleScene.Scripts.ARPlaneManager).FileId));
            Assert.That(tap["_panel"].FileId, Is.EqualTo(s.Component(SampleScene.Scripts.WaterEffectsPanel).FileId), "taps on the panel do not move the water");
            Assert.That(tap["_hideUntilPlaced"].Bool, Is.True);

            UnityYamlObject pinch = s.Component(SampleScene.Scripts.PinchToResize);
            Assert.That(pinch["_scaleTarget"].FileId, Is.EqualTo(waterTransform.FileId), "a pinch scales the water (and the boats on it)");
            Assert.That(pinch["_minScale"].Float, Is.LessThan(pinch["_initialScale"].Float));
            Assert.That(pinch["_maxScale"].Float, Is.GreaterThan(pinch["_initialScale"].Float));

            UnityYamlObject panel = s.Component(SampleScene.Scripts.WaterEffectsPanel);
            UnityYamlObject surface = s.Scene[panel["_water"].FileId];
            Assert.That(surface.Stripped, Is.True);
            Assert.That(surface["m_CorrespondingSourceObject"].FileId, Is.EqualTo(s.PrefabComponent(SampleScene.Scripts.WaterSurface).FileId), "the panel switches the WaterSurface");
            Assert.That(surface["m_Script"].Guid, Is.EqualTo(SampleScene.Scripts.WaterSurface));
            Assert.That(s.Scene[surface["m_GameObject"].FileId]["m_CorrespondingSourceObject"].FileId, Is.EqualTo(s.PrefabRootTransform["m_GameObject"].FileId));

            // The governor steps that same WaterSurface's tier, with the 30 fps camera's budget.
            UnityYamlObject governor = s.Component(SampleScene.Scripts.WaterQualityGovernor);
            Assert.That(governor["_water"].FileId, Is.EqualTo(surface.FileId), "the governor steps the water's tier");
            Assert.That(governor["m_GameObject"].FileId, Is.EqualTo(s.Component(SampleScene.Scripts.FrameTimeOverlay)["m_GameObject"].FileId), "on AR Water Demo, with the sample's scripts");
            Assert.That(governor["_budgetMs"].Float, Is.EqualTo(1000f / 30f).Within(1e-4f));
            Assert.That(governor["m_Enabled"].Int, Is.EqualTo(1));

            UnityYamlObject overlay = s.Component(SampleScene.Scripts.FrameTimeOverlay);
            Assert.That(overlay["_windowSeconds"].Float, Is.GreaterThan(0f));

            // The sample's lean reflection renderer (index 1 of its URP asset) for the water's reflection.
            Assert.That(s.IntValue(s.PrefabComponent(SampleScene.Scripts.PlanarReflection), "_rendererIndex"), Is.EqualTo(1));
        }

        [Test]
        public void TheBoatsAreBoatPrefabInstancesOnTheWater()
        {
            SampleScene s = Load();
            string boatGuid = AssetGuids.Of(AssetGuids.BoatPrefab);
            UnityYamlFile boat = AssetGuids.Load(AssetGuids.BoatPrefab);
            List<UnityYamlObject> boats = s.Instances(boatGuid).ToList();
            Assert.That(boats, Has.Count.EqualTo(3));
            UnityYamlObject waterTransform = s.Stripped(s.PrefabRootTransform);
            var added = s.WaterInstance["m_Modification"]["m_AddedGameObjects"].Items.ToList();
            Assert.That(added.Select(a => a["targetCorrespondingSourceObject"].FileId), Is.All.EqualTo(s.PrefabRootTransform.FileId));
            foreach (UnityYamlObject b in boats)
            {
                Assert.That(b["m_Modification"]["m_TransformParent"].FileId, Is.EqualTo(waterTransform.FileId), "boats ride on the water, so TapToPlace and a pinch move them too");
                UnityYamlObject root = s.Scene.Objects.Single(o => o.Stripped && o["m_PrefabInstance"].FileId == b.FileId && o.ClassId == 4);
                Assert.That(added.Select(a => a["addedObject"].FileId), Does.Contain(root.FileId));
            }

            // Low-poly boats from Unity's built-in meshes (Library/unity default resources) with URP Lit materials.
            var builtin = new Dictionary<long, string> { [10202] = "Cube", [10206] = "Cylinder", [10208] = "Capsule" };
            List<UnityYamlObject> filters = boat.OfType("MeshFilter").ToList();
            Assert.That(filters.Select(f => builtin.GetValueOrDefault(f["m_Mesh"].FileId)), Is.EquivalentTo(new[] { "Capsule", "Cylinder", "Cube" }));
            Assert.That(filters.Select(f => f["m_Mesh"].Guid), Is.All.EqualTo("0000000000000000e000000000000000"));
            Assert.That(boat.OfType("GameObject").Select(g => g["m_Layer"].Int), Is.All.EqualTo(0), "on Default, which the reflection draws");
            string lit = AssetGuids.Unity("Shader \"Universal Render Pipeline/Lit\"");
            foreach (YamlNode m in boat.OfType("MeshRenderer").SelectMany(r => r["m_Materials"].Items))
                Assert.That(AssetGuids.Load(MaterialPath(m.Guid))[2100000]["m_Shader"].Guid, Is.EqualTo(lit));
        }

        [Test]
        public void EveryReferenceIntoAnotherOfOurFilesNamesAnObjectOfThatFile()
        {
            // The lint checks GUIDs and local fileIDs; this checks the fileID half of {fileID, guid} pairs that
            // point into our prefabs and materials, and that each modification's property exists there.
            foreach (string path in new[] { AssetGuids.Scene, AssetGuids.WaterPrefab, AssetGuids.BoatPrefab })
            {
                string text = File.ReadAllText(AssetGuids.Full(path));
                foreach (Match m in Regex.Matches(text, @"\{fileID: (-?\d+), guid: ([0-9a-f]{32}), type: (\d)\}"))
                {
                    string target = YamlPathOf(m.Groups[2].Value);
                    if (target == null) continue;
                    long fileId = long.Parse(m.Groups[1].Value);
                    if (target.EndsWith(".prefab", StringComparison.Ordinal) && fileId == 100100000) continue; // the prefab asset itself
                    Assert.That(AssetGuids.Load(target).Contains(fileId), Is.True, $"{path}: {m.Value} names no object of {target}");
                }
            }

            UnityYamlFile scene = AssetGuids.Load(AssetGuids.Scene);
            foreach (UnityYamlObject instance in scene.OfType("PrefabInstance"))
            {
                UnityYamlFile source = AssetGuids.Load(YamlPathOf(instance["m_SourcePrefab"].Guid));
                foreach (YamlNode mod in instance["m_Modification"]["m_Modifications"].Items)
                {
                    Assert.That(mod["target"].Guid, Is.EqualTo(instance["m_SourcePrefab"].Guid));
                    YamlNode node = source[mod["target"].FileId].Body;
                    string property = mod["propertyPath"].Text;
                    foreach (string part in Regex.Replace(property, @"\.Array\.data\[\d+\]$", string.Empty).Split('.')) node = node[part];
                    if (property.EndsWith("]", StringComparison.Ordinal)) Assert.That(node.Items, Is.Not.Empty, property);
                }
                foreach (UnityYamlObject stripped in scene.Objects.Where(o => o.Stripped && o["m_PrefabInstance"].FileId == instance.FileId))
                    Assert.That(source[stripped["m_CorrespondingSourceObject"].FileId].ClassId, Is.EqualTo(stripped.ClassId), stripped.ToString());
            }
        }

        static Dictionary<string, string> s_Yaml;

        // Our .prefab/.mat/.unity/.asset file with this GUID (repo-relative), or null.
        static string YamlPathOf(string guid)
        {
            if (s_Yaml == null)
            {
                s_Yaml = new Dictionary<string, string>();
                foreach (string folder in new[] { "Materials", "Prefabs", "Samples~/ARWaterDemo" })
                    foreach (string file in Directory.EnumerateFiles(AssetGuids.Full(folder), "*", SearchOption.AllDirectories))
                    {
                        string ext = Path.GetExtension(file);
                        if (ext != ".prefab" && ext != ".mat" && ext != ".unity" && ext != ".asset") continue;
                        string relative = Path.GetRelativePath(RepoPaths.Root, file).Replace('\\', '/');
                        s_Yaml[AssetGuids.Of(relative)] = relative;
                    }
            }
            return s_Yaml.GetValueOrDefault(guid);
        }

        static string MaterialPath(string guid) => YamlPathOf(guid) ?? throw new AssertionException("no material of ours with guid " + guid);
    }
}
