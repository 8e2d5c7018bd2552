// The run report page: summary, plots and 3D replay, all driven by one time (the slider).
import './style.css';
import { loadRunData } from './data.js';
import { renderSummary, renderFiles } from './summary.js';
import { renderPlots } from './plots.js';
import { renderReplay } from './replay.js';
import { renderCampaign, loadCampaignResults } from './campaign.js';

function start() {
  const data = loadRunData();
  if (data.meta.campaign) {
    data.results = loadCampaignResults(data.problems);
    renderCampaign(data);
    document.body.dataset.ready = 'true';
    return;
  }
  const summary_view = renderSummary(data);
  renderFiles(data);
  // The replay first: the plots' grid width depends on the page's final layout.
  const replay = renderReplay(document.getElementById('replay'), data.replay);
  const plots = renderPlots(document.getElementById('plots'), data);

  const ranges = [replay.range, plots.range].filter(Boolean);
  const t0 = ranges.length ? Math.min(...ranges.map((r) => r.t0)) : 0;
  const t1 = ranges.length ? Math.max(...ranges.map((r) => r.t1)) : 0;
  const slider = document.getElementById('slider');
  const play_button = document.getElementById('play');
  const speed = document.getElementById('speed');
  const time_label = document.getElementById('time');
  const phase_label = document.getElementById('phase-now');
  const STEPS = 2000;
  slider.max = String(STEPS);
  const state = { t: t0, playing: false, last: null };

  const setTime = (t, from_slider = false) => {
    state.t = Math.min(Math.max(t, t0), t1);
    if (!from_slider) slider.value = String(t1 > t0 ? Math.round(((state.t - t0) / (t1 - t0)) * STEPS) : 0);
    time_label.textContent = `t = ${state.t.toFixed(3)} s`;
    const phase = (plots.phases || []).find((p) => state.t >= p.t0 && state.t <= p.t1);
    phase_label.textContent = phase ? `phase: ${phase.name}` : '';
    replay.setTime(state.t);
    plots.setTime(state.t);
  };
  const tick = (now) => {
    if (!state.playing) return;
    if (state.last !== null) {
      const t = state.t + ((now - state.last) / 1000) * Number(speed.value);
      setTime(t);
      if (t >= t1) { pause(); return; }
    }
    state.last = now;
    requestAnimationFrame(tick);
  };
  const play = () => {
    if (t1 <= t0) return;
    if (state.t >= t1) setTime(t0);
    state.playing = true;
    state.last = null;
    play_button.innerHTML = '&#10074;&#10074; pause';
    requestAnimationFrame(tick);
  };
  const pause = () => {
    state.playing = false;
    play_button.innerHTML = '&#9654; play';
  };
  play_button.addEventListener('click', () => (state.playing ? pause() : play()));
  slider.addEventListener('input', () => {
    pause();
    setTime(t0 + (Number(slider.value) / STEPS) * (t1 - t0), true);
  });
  document.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); state.playing ? pause() : play(); }
  });
  if (t1 <= t0) document.getElementById('timebar-section').hidden = true;
  setTime(t0);

  // For people and for the browser test (tests/report/): what is on the page.
  window.taskframeReport = {
    status: summary_view.status,
    expectations: summary_view.expectations.map((e) => ({ path: e.path, ok: e.ok })),
    problems: data.problems,
    range: { t0, t1 },
    time: () => state.t,
    playing: () => state.playing,
    setTime,
    play,
    pause,
    replayAvailable: replay.available,
    replayFrame: () => replay.frame(),
    plots: plots.plots.map((p) => ({
      title: p.title, series: p.series, points: p.points,
      cursorLeft: () => p.u.cursor.left,
      markerLeft: () => Number(p.marker.dataset.left),
    })),
  };
  document.body.dataset.ready = 'true';
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
