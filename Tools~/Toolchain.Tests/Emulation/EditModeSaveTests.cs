using NUnit.Framework;
using SailingPlus.ARWater.Editor;
using SailingPlus.ARWater.Tools.Emulation;
using UnityEditor.SceneManagement;
using UnityEngine;
using UnityEngine.Emulation;
using UnityEngine.SceneManagement;

namespace SailingPlus.ARWater.Tools.Tests.Emulation
{
    // In Edit Mode the water and its caustics render with DontSave copies (Runtime/EditModeSave.cs); a save must find
    // the renderers holding what the user gave them, as Unity writes what is there while sceneSaving/prefabSaving run.
    [NonParallelizable]
    public class EditModeSaveTests
    {
        GameObject _root;
        MeshRenderer _waterRenderer, _causticsRenderer;
        MeshFilter _waterFilter, _causticsFilter;
        WaterSurface _water;
        CausticsPlane _caustics;

        [SetUp]
        public void SetUp()
        {
            Engine.isPlaying = false;
            EmulatedPackage.NewLoader().InstallInEditor();
            _root = ARWaterMenu.Create(null);
            _water = _root.GetComponent<WaterSurface>();
            _water.size = new Vector2(2f, 3f);
            _water.causticsTarget = CausticsTarget.Plane;
            _caustics = _root.GetComponentInChildren<CausticsPlane>();
            _waterRenderer = _root.GetComponent<MeshRenderer>();
            _waterFilter = _root.GetComponent<MeshFilter>();
            _causticsRenderer = _caustics.GetComponent<MeshRenderer>();
            _causticsFilter = _caustics.GetComponent<MeshFilter>();
            PlayerLoop.Frame(1f / 30f);
            PlayerLoop.Frame(1f / 30f);
        }

        [TearDown]
        public void TearDown()
        {
            Engine.Reset();
            AssetLoader.UninstallFromEditor();
        }

        void AssertTheCopiesRender()
        {
            Assert.That(_water.runtimeMaterial, Is.Not.Null);
            Assert.That(_waterRenderer.sharedMaterial, Is.SameAs(_water.runtimeMaterial));
            Assert.That(_waterFilter.sharedMesh, Is.Not.SameAs(ARWaterAssets.HorizontalQuad()));
            Assert.That(_waterFilter.sharedMesh.vertices[2].x, Is.EqualTo(1f).Within(1e-6f), "the water's size, not the menu's unit quad");
            Assert.That(_causticsRenderer.sharedMaterial, Is.SameAs(_caustics.runtimeMaterial));
            Assert.That(_causticsRenderer.enabled, Is.True);
            Assert.That(_causticsFilter.sharedMesh, Is.Not.SameAs(ARWaterAssets.HorizontalQuad()));
        }

        void AssertTheUsersOwnAreIn()
        {
            Assert.That(_waterRenderer.sharedMaterial, Is.SameAs(ARWaterAssets.WaterMaterial()));
            Assert.That(_waterFilter.sharedMesh, Is.SameAs(ARWaterAssets.HorizontalQuad()));
            Assert.That(_causticsRenderer.sharedMaterial, Is.SameAs(ARWaterAssets.CausticsMaterial()));
            Assert.That(_causticsFilter.sharedMesh, Is.SameAs(ARWaterAssets.HorizontalQuad()));
            Assert.That(_causticsRenderer.enabled, Is.True, "as the menu left it");
        }

        [Test]
        public void ASceneSaveFindsTheUsersMeshesAndMaterialsAndTheCopiesComeBackAfterIt()
        {
            AssertTheCopiesRender();
            int checkedInSave = 0;
            EditorSceneManager.SceneSavingCallback check = (scene, path) =>
            {
                AssertTheUsersOwnAreIn();
                checkedInSave++;
            };
            EditorSceneManager.sceneSaving += check;
            try { Assert.That(EditorSceneManager.SaveScene(SceneManager.GetActiveScene()), Is.True); }
            finally { EditorSceneManager.sceneSaving -= check; }
            Assert.That(checkedInSave, Is.EqualTo(1));
            AssertTheCopiesRender();
        }

        [Test]
        public void APrefabModeSaveFindsTheUsersMeshesAndMaterialsAndTheCopiesComeBackAfterIt()
        {
            int checkedInSave = 0;
            System.Action<GameObject> check = root =>
            {
                AssertTheUsersOwnAreIn();
                checkedInSave++;
            };
            UnityEditor.SceneManagement.PrefabStage.prefabSaving += check;
            try { UnityEditor.SceneManagement.PrefabStage.EmulateSave(_root); }
            finally { UnityEditor.SceneManagement.PrefabStage.prefabSaving -= check; }
            Assert.That(checkedInSave, Is.EqualTo(1));
            AssertTheCopiesRender();
        }

        [Test]
        public void PressingPlayHandsTheRendererItsOwnBackBeforeEditModeEndsAndTheNextUpdateTakesOver()
        {
            int checkedThen = 0;
            System.Action<UnityEditor.PlayModeStateChange> check = state =>
            {
                AssertTheUsersOwnAreIn();
                checkedThen++;
            };
            // Subscribed after the components: it sees what they left.
            UnityEditor.EditorApplication.playModeStateChanged += check;
            try { UnityEditor.EditorApplication.RaisePlayModeStateChanged(UnityEditor.PlayModeStateChange.ExitingEditMode); }
            finally { UnityEditor.EditorApplication.playModeStateChanged -= check; }
            Assert.That(checkedThen, Is.EqualTo(1));
            // Play Mode entered without a domain reload keeps the components: their next update renders the copies again.
            PlayerLoop.Frame(1f / 30f);
            AssertTheCopiesRender();
        }

        [Test]
        public void InPlayModeNothingIsTakenOutForASave()
        {
            Engine.Reset();
            Engine.isPlaying = true;
            EmulatedPackage.NewLoader().InstallInEditor();
            SetUpAgainInPlayMode();
            Material copy = _water.runtimeMaterial;
            Assert.That(copy, Is.Not.Null);
            EditorSceneManager.SaveScene(SceneManager.GetActiveScene());
            Assert.That(_water.runtimeMaterial, Is.SameAs(copy));
            Assert.That(_waterRenderer.sharedMaterial, Is.SameAs(copy));
        }

        void SetUpAgainInPlayMode()
        {
            _root = ARWaterMenu.Create(null);
            _water = _root.GetComponent<WaterSurface>();
            _waterRenderer = _root.GetComponent<MeshRenderer>();
            PlayerLoop.Frame(1f / 30f);
        }
    }
}
