#if UNITY_EDITOR
using System;
using UnityEditor;
using UnityEditor.SceneManagement;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace SailingPlus.ARWater
{
    // Edit Mode: a component's runtime mesh and material are DontSave, so a scene or prefab saved while they sit in
    // its renderer would store None there. It takes them out for the save and puts them back after it, and takes them
    // out when Play is pressed, before Unity keeps the scenes to restore after Play Mode.
    internal sealed class EditModeSave
    {
        readonly Action _takeOut;
        readonly Action _putBack;
        readonly EditorSceneManager.SceneSavingCallback _sceneSaving;
        readonly EditorSceneManager.SceneSavedCallback _sceneSaved;
        readonly Action<GameObject> _prefabSaving;
        readonly Action<GameObject> _prefabSaved;
        readonly Action<PlayModeStateChange> _playModeChanged;
        bool _subscribed;
        bool _out;

        public EditModeSave(Action takeOut, Action putBack)
        {
            _takeOut = takeOut;
            _putBack = putBack;
            _sceneSaving = (Scene scene, string path) => TakeOut();
            _sceneSaved = scene => PutBack();
            _prefabSaving = root => TakeOut();
            _prefabSaved = root => PutBack();
            _playModeChanged = state =>
            {
                if (state == PlayModeStateChange.ExitingEditMode) TakeOut();
            };
        }

        // Taken out: the renderer holds its own mesh and material until PutBack.
        public bool isOut => _out;

        public void Enable()
        {
            if (_subscribed || Application.isPlaying) return;
            _subscribed = true;
            EditorSceneManager.sceneSaving += _sceneSaving;
            EditorSceneManager.sceneSaved += _sceneSaved;
            PrefabStage.prefabSaving += _prefabSaving;
            PrefabStage.prefabSaved += _prefabSaved;
            EditorApplication.playModeStateChanged += _playModeChanged;
        }

        public void Disable()
        {
            if (!_subscribed) return;
            _subscribed = false;
            _out = false;
            EditorSceneManager.sceneSaving -= _sceneSaving;
            EditorSceneManager.sceneSaved -= _sceneSaved;
            PrefabStage.prefabSaving -= _prefabSaving;
            PrefabStage.prefabSaved -= _prefabSaved;
            EditorApplication.playModeStateChanged -= _playModeChanged;
        }

        void TakeOut()
        {
            if (_out) return;
            _out = true;
            _takeOut();
        }

        // Also called by the component's next update: after Play was pressed, or should a failed save never raise the
        // saved event.
        public void PutBack()
        {
            if (!_out) return;
            _out = false;
            _putBack();
        }
    }
}
#endif
