""" Contains all the data models used in inputs/outputs """

from .analysis_in import AnalysisIn
from .analysis_in_count_target import AnalysisInCountTarget
from .analysis_in_l_model import AnalysisInLModel
from .analysis_list import AnalysisList
from .analysis_list_item import AnalysisListItem
from .analysis_list_item_params import AnalysisListItemParams
from .analysis_list_item_summary_type_0 import AnalysisListItemSummaryType0
from .analysis_list_item_withdrawn_type_0 import AnalysisListItemWithdrawnType0
from .analysis_out import AnalysisOut
from .analysis_out_params import AnalysisOutParams
from .analysis_out_result_type_0 import AnalysisOutResultType0
from .analysis_out_withdrawn_type_0 import AnalysisOutWithdrawnType0
from .audit_list import AuditList
from .audit_out import AuditOut
from .audit_out_after_type_0 import AuditOutAfterType0
from .audit_out_before_type_0 import AuditOutBeforeType0
from .by_player_id import ByPlayerId
from .by_player_name import ByPlayerName
from .by_session import BySession
from .completion_rule import CompletionRule
from .completion_rule_combine import CompletionRuleCombine
from .condition_summary import ConditionSummary
from .consent_in import ConsentIn
from .consent_out import ConsentOut
from .consent_versions import ConsentVersions
from .curation_list_audit_action_type_0 import CurationListAuditActionType0
from .dashboard_compare_what import DashboardCompareWhat
from .dashboard_counts_source_type_0 import DashboardCountsSourceType0
from .dashboard_run_curves_what import DashboardRunCurvesWhat
from .dashboard_run_values_which import DashboardRunValuesWhich
from .dashboard_success_over_time_source_type_0 import DashboardSuccessOverTimeSourceType0
from .dashboard_trajectories_source_type_0 import DashboardTrajectoriesSourceType0
from .deleted import Deleted
from .demo_filter_in import DemoFilterIn
from .demo_filter_in_source_type_0 import DemoFilterInSourceType0
from .demonstration_out import DemonstrationOut
from .demonstration_out_physics import DemonstrationOutPhysics
from .demonstration_out_source import DemonstrationOutSource
from .demonstration_out_trajectory import DemonstrationOutTrajectory
from .demonstration_page import DemonstrationPage
from .demonstration_summary import DemonstrationSummary
from .demonstration_summary_source import DemonstrationSummarySource
from .demonstrations_export_jsonl_quality_type_0 import DemonstrationsExportJsonlQualityType0
from .demonstrations_export_jsonl_source_type_0 import DemonstrationsExportJsonlSourceType0
from .demonstrations_export_minari_quality_type_0 import DemonstrationsExportMinariQualityType0
from .demonstrations_export_minari_source_type_0 import DemonstrationsExportMinariSourceType0
from .demonstrations_export_npz_quality_type_0 import DemonstrationsExportNpzQualityType0
from .demonstrations_export_npz_source_type_0 import DemonstrationsExportNpzSourceType0
from .demonstrations_export_parquet_quality_type_0 import DemonstrationsExportParquetQualityType0
from .demonstrations_export_parquet_source_type_0 import DemonstrationsExportParquetSourceType0
from .demonstrations_list_demonstrations_quality_type_0 import DemonstrationsListDemonstrationsQualityType0
from .demonstrations_list_demonstrations_source_type_0 import DemonstrationsListDemonstrationsSourceType0
from .error_detail import ErrorDetail
from .error_out import ErrorOut
from .figure_out import FigureOut
from .figure_out_data_item import FigureOutDataItem
from .figure_out_layout import FigureOutLayout
from .game_out import GameOut
from .game_out_meta_type_0 import GameOutMetaType0
from .game_out_physics import GameOutPhysics
from .game_out_source import GameOutSource
from .health_out import HealthOut
from .health_out_frames_via import HealthOutFramesVia
from .imported import Imported
from .inactivity import Inactivity
from .job_kind import JobKind
from .job_list import JobList
from .job_out import JobOut
from .job_out_links import JobOutLinks
from .job_out_result import JobOutResult
from .job_status import JobStatus
from .join_in import JoinIn
from .joined import Joined
from .label_in import LabelIn
from .label_in_quality_type_0 import LabelInQualityType0
from .label_list import LabelList
from .label_out import LabelOut
from .label_out_target import LabelOutTarget
from .label_state import LabelState
from .marked_out import MarkedOut
from .marked_out_kind import MarkedOutKind
from .maze_brief import MazeBrief
from .mazes_out import MazesOut
from .outcome import Outcome
from .outcome_out import OutcomeOut
from .panel_ids import PanelIds
from .panel_params import PanelParams
from .participant_out import ParticipantOut
from .participant_row import ParticipantRow
from .participant_table import ParticipantTable
from .participant_table_counts import ParticipantTableCounts
from .play_session_out import PlaySessionOut
from .player_count import PlayerCount
from .player_count_source import PlayerCountSource
from .players_out import PlayersOut
from .progress_out import ProgressOut
from .radius_summary import RadiusSummary
from .replay_episode import ReplayEpisode
from .replay_episode_trajectory import ReplayEpisodeTrajectory
from .replay_out import ReplayOut
from .replay_out_physics import ReplayOutPhysics
from .replay_out_source import ReplayOutSource
from .results_document import ResultsDocument
from .results_document_analyses_item import ResultsDocumentAnalysesItem
from .results_document_conditions_item import ResultsDocumentConditionsItem
from .results_document_config import ResultsDocumentConfig
from .results_document_demonstrations import ResultsDocumentDemonstrations
from .results_document_maze import ResultsDocumentMaze
from .results_document_scorecard_type_0 import ResultsDocumentScorecardType0
from .results_document_timing import ResultsDocumentTiming
from .rule_out import RuleOut
from .run_in import RunIn
from .run_in_conditions_item import RunInConditionsItem
from .run_in_count_target import RunInCountTarget
from .run_in_l_model import RunInLModel
from .run_in_maze import RunInMaze
from .run_list import RunList
from .run_out import RunOut
from .run_out_params import RunOutParams
from .run_out_withdrawn_type_0 import RunOutWithdrawnType0
from .run_summary import RunSummary
from .run_summary_analyses_type_0_item import RunSummaryAnalysesType0Item
from .run_summary_config_type_0 import RunSummaryConfigType0
from .run_summary_demonstrations_type_0 import RunSummaryDemonstrationsType0
from .run_summary_scorecard_type_0 import RunSummaryScorecardType0
from .run_summary_timing_type_0 import RunSummaryTimingType0
from .session_in import SessionIn
from .session_in_source import SessionInSource
from .session_out import SessionOut
from .shipped_maze import ShippedMaze
from .source_counts import SourceCounts
from .stats_out import StatsOut
from .stats_out_by_source import StatsOutBySource
from .study_in import StudyIn
from .study_list import StudyList
from .study_out import StudyOut
from .study_out_inactivity import StudyOutInactivity
from .study_out_panel_params import StudyOutPanelParams
from .study_out_participants import StudyOutParticipants
from .study_patch import StudyPatch
from .study_public import StudyPublic
from .study_public_panel_params import StudyPublicPanelParams
from .sweep_cell_out import SweepCellOut
from .sweep_cell_out_links import SweepCellOutLinks
from .sweep_cell_out_settings import SweepCellOutSettings
from .sweep_cell_out_status import SweepCellOutStatus
from .sweep_cell_out_summary_type_0 import SweepCellOutSummaryType0
from .sweep_in import SweepIn
from .sweep_in_cells_type_0_item import SweepInCellsType0Item
from .sweep_in_grid_type_0 import SweepInGridType0
from .sweep_list import SweepList
from .sweep_out import SweepOut
from .sweep_out_params import SweepOutParams
from .sweep_out_withdrawn_type_0 import SweepOutWithdrawnType0
from .tick_ms import TickMs
from .withdrawal_list import WithdrawalList
from .withdrawal_out import WithdrawalOut
from .withdrawal_out_report import WithdrawalOutReport
from .withdrawal_out_subject import WithdrawalOutSubject

__all__ = (
    "AnalysisIn",
    "AnalysisInCountTarget",
    "AnalysisInLModel",
    "AnalysisList",
    "AnalysisListItem",
    "AnalysisListItemParams",
    "AnalysisListItemSummaryType0",
    "AnalysisListItemWithdrawnType0",
    "AnalysisOut",
    "AnalysisOutParams",
    "AnalysisOutResultType0",
    "AnalysisOutWithdrawnType0",
    "AuditList",
    "AuditOut",
    "AuditOutAfterType0",
    "AuditOutBeforeType0",
    "ByPlayerId",
    "ByPlayerName",
    "BySession",
    "CompletionRule",
    "CompletionRuleCombine",
    "ConditionSummary",
    "ConsentIn",
    "ConsentOut",
    "ConsentVersions",
    "CurationListAuditActionType0",
    "DashboardCompareWhat",
    "DashboardCountsSourceType0",
    "DashboardRunCurvesWhat",
    "DashboardRunValuesWhich",
    "DashboardSuccessOverTimeSourceType0",
    "DashboardTrajectoriesSourceType0",
    "Deleted",
    "DemoFilterIn",
    "DemoFilterInSourceType0",
    "DemonstrationOut",
    "DemonstrationOutPhysics",
    "DemonstrationOutSource",
    "DemonstrationOutTrajectory",
    "DemonstrationPage",
    "DemonstrationsExportJsonlQualityType0",
    "DemonstrationsExportJsonlSourceType0",
    "DemonstrationsExportMinariQualityType0",
    "DemonstrationsExportMinariSourceType0",
    "DemonstrationsExportNpzQualityType0",
    "DemonstrationsExportNpzSourceType0",
    "DemonstrationsExportParquetQualityType0",
    "DemonstrationsExportParquetSourceType0",
    "DemonstrationsListDemonstrationsQualityType0",
    "DemonstrationsListDemonstrationsSourceType0",
    "DemonstrationSummary",
    "DemonstrationSummarySource",
    "ErrorDetail",
    "ErrorOut",
    "FigureOut",
    "FigureOutDataItem",
    "FigureOutLayout",
    "GameOut",
    "GameOutMetaType0",
    "GameOutPhysics",
    "GameOutSource",
    "HealthOut",
    "HealthOutFramesVia",
    "Imported",
    "Inactivity",
    "JobKind",
    "JobList",
    "JobOut",
    "JobOutLinks",
    "JobOutResult",
    "JobStatus",
    "Joined",
    "JoinIn",
    "LabelIn",
    "LabelInQualityType0",
    "LabelList",
    "LabelOut",
    "LabelOutTarget",
    "LabelState",
    "MarkedOut",
    "MarkedOutKind",
    "MazeBrief",
    "MazesOut",
    "Outcome",
    "OutcomeOut",
    "PanelIds",
    "PanelParams",
    "ParticipantOut",
    "ParticipantRow",
    "ParticipantTable",
    "ParticipantTableCounts",
    "PlayerCount",
    "PlayerCountSource",
    "PlayersOut",
    "PlaySessionOut",
    "ProgressOut",
    "RadiusSummary",
    "ReplayEpisode",
    "ReplayEpisodeTrajectory",
    "ReplayOut",
    "ReplayOutPhysics",
    "ReplayOutSource",
    "ResultsDocument",
    "ResultsDocumentAnalysesItem",
    "ResultsDocumentConditionsItem",
    "ResultsDocumentConfig",
    "ResultsDocumentDemonstrations",
    "ResultsDocumentMaze",
    "ResultsDocumentScorecardType0",
    "ResultsDocumentTiming",
    "RuleOut",
    "RunIn",
    "RunInConditionsItem",
    "RunInCountTarget",
    "RunInLModel",
    "RunInMaze",
    "RunList",
    "RunOut",
    "RunOutParams",
    "RunOutWithdrawnType0",
    "RunSummary",
    "RunSummaryAnalysesType0Item",
    "RunSummaryConfigType0",
    "RunSummaryDemonstrationsType0",
    "RunSummaryScorecardType0",
    "RunSummaryTimingType0",
    "SessionIn",
    "SessionInSource",
    "SessionOut",
    "ShippedMaze",
    "SourceCounts",
    "StatsOut",
    "StatsOutBySource",
    "StudyIn",
    "StudyList",
    "StudyOut",
    "StudyOutInactivity",
    "StudyOutPanelParams",
    "StudyOutParticipants",
    "StudyPatch",
    "StudyPublic",
    "StudyPublicPanelParams",
    "SweepCellOut",
    "SweepCellOutLinks",
    "SweepCellOutSettings",
    "SweepCellOutStatus",
    "SweepCellOutSummaryType0",
    "SweepIn",
    "SweepInCellsType0Item",
    "SweepInGridType0",
    "SweepList",
    "SweepOut",
    "SweepOutParams",
    "SweepOutWithdrawnType0",
    "TickMs",
    "WithdrawalList",
    "WithdrawalOut",
    "WithdrawalOutReport",
    "WithdrawalOutSubject",
)
