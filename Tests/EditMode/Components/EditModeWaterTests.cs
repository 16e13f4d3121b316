using System.Collections;
using NUnit.Framework;
using SailingPlus.ARWater.Editor;
using UnityEditor;
using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;
using UnityEngine.TestTools;

namespace SailingPlus.ARWater.Tests
{
    // The water outside Play Mode: GameObject > Sailing+ > AR Water shows the surface at its size, with the analytic
    // reflection (no reflection camera), and the caustics follow it.
    public class EditModeWaterTests
    {
        GameObject _root;

        // The Editor runs the player loop once the menu has changed the scene. (Created in the test, not in SetUp:
        // the emulated engine starts fresh after SetUp.)
        IEnumerator CreateFromMenu()
        {
            Assume.That(Application.isPlaying, Is.False);
            _root = ARWaterMenu.Create(null);
            yield return OneEditorUpdate();
        }

        RenderPipelineAsset _savedDefault, _savedQuality;
        UniversalRendererData _rendererData;
        UniversalRenderPipelineAsset _pipeline;

        // URP active, as in a user's project, so that only Edit Mode keeps the planar tier off.
        [SetUp]
        public void SetUp()
        {
            _savedDefault = GraphicsSettings.defaultRenderPipeline;
            _savedQuality = QualitySettings.renderPipeline;
            if (GraphicsSettings.currentRenderPipeline is UniversalRenderPipelineAsset) return;
            _rendererData = ScriptableObject.CreateInstance<UniversalRendererData>();
            _pipeline = UniversalRenderPipelineAsset.Create(_rendererData);
            QualitySettings.renderPipeline = null;
            GraphicsSettings.defaultRenderPipeline = _pipeline;
        }

        [TearDown]
        public void TearDown()
        {
            if (_root != null) Object.DestroyImmediate(_root);
            if (_pipeline == null) return;
            GraphicsSettings.defaultRenderPipeline = _savedDefault;
            QualitySettings.renderPipeline = _savedQuality;
            Object.DestroyImmediate(_pipeline);
            Object.DestroyImmediate(_rendererData);
        }

        static Vector3 Extent(Mesh mesh)
        {
            Vector3 min = Vector3.positiveInfinity, max = Vector3.negativeInfinity;
            foreach (Vector3 v in mesh.vertices)
            {
                min = Vector3.Min(min, v);
                max = Vector3.Max(max, v);
            }
            return max - min;
        }

        // `yield return null` resumes after Update: the next one comes after that frame's LateUpdate too.
        static IEnumerator OneEditorUpdate()
        {
            for (int i = 0; i < 2; i++)
            {
                EditorApplication.QueuePlayerLoopUpdate();
                yield return null;
            }
        }

        [UnityTest]
        public IEnumerator TheWaterRendersItsOwnMeshAndMaterialAndASizeChangeReachesTheMeshAtOnce()
        {
            yield return CreateFromMenu();
            var water = _root.GetComponent<WaterSurface>();
            var filter = _root.GetComponent<MeshFilter>();
            Assert.That(water.isReady, Is.True, water.problems.ToString());
            Assert.That(_root.GetComponent<MeshRenderer>().sharedMaterial, Is.SameAs(water.runtimeMaterial));
            Assert.That(filter.sharedMesh, Is.Not.SameAs(ARWaterAssets.HorizontalQuad()));

            var serialized = new SerializedObject(water);
            serialized.FindProperty("_size").vector2Value = new Vector2(2.5f, 1.5f);
            serialized.ApplyModifiedProperties();

            Vector3 extent = Extent(filter.sharedMesh);
            Assert.That(extent.x, Is.EqualTo(2.5f).Within(1e-5f));
            Assert.That(extent.z, Is.EqualTo(1.5f).Within(1e-5f));
        }

        [UnityTest]
        public IEnumerator ThePlanarTierShowsTheAnalyticReflectionWithoutACameraOrAWarning()
        {
            yield return CreateFromMenu();
            var water = _root.GetComponent<WaterSurface>();
            Assert.That(water.quality, Is.EqualTo(WaterQuality.High));
            Assert.That(water.reflection, Is.EqualTo(ReflectionMode.Planar));
            Assert.That(water.problems & WaterProblems.PipelineNotUniversal, Is.EqualTo(WaterProblems.None));
            Assert.That(water.effects.reflection, Is.EqualTo(ReflectionMode.Analytic));
            Assert.That(water.problems & WaterProblems.MissingPlanarReflection, Is.EqualTo(WaterProblems.None));
            Assert.That(_root.GetComponent<PlanarReflection>().reflectionCamera, Is.Null);
            LogAssert.NoUnexpectedReceived();
        }

        [UnityTest]
        public IEnumerator DisablingGivesTheRendererItsOwnMeshAndMaterialBack()
        {
            yield return CreateFromMenu();
            Assert.That(_root.GetComponent<MeshRenderer>().sharedMaterial, Is.Not.SameAs(ARWaterAssets.WaterMaterial()));
            _root.GetComponent<WaterSurface>().enabled = false;
            Assert.That(_root.GetComponent<MeshRenderer>().sharedMaterial, Is.SameAs(ARWaterAssets.WaterMaterial()));
            Assert.That(_root.GetComponent<MeshFilter>().sharedMesh, Is.SameAs(ARWaterAssets.HorizontalQuad()));
        }

        [UnityTest]
        public IEnumerator TheCausticsPlaneTakesTheWatersFlowInEditMode()
        {
            yield return CreateFromMenu();
            var water = _root.GetComponent<WaterSurface>();
            water.causticsTarget = CausticsTarget.Plane;
            var caustics = _root.GetComponentInChildren<CausticsPlane>();
            yield return OneEditorUpdate();

            Assert.That(caustics.isActive, Is.True);
            Assert.That(caustics.GetComponent<MeshRenderer>().sharedMaterial, Is.SameAs(caustics.runtimeMaterial));
            Assert.That(caustics.runtimeMaterial.GetVector(ShaderIDs.FlowPhase), Is.EqualTo(water.runtimeMaterial.GetVector(ShaderIDs.FlowPhase)));
            Assert.That(Extent(caustics.GetComponent<MeshFilter>().sharedMesh).x, Is.EqualTo(water.worldSize.x).Within(1e-4f));
        }
    }
}
