from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.demonstrations_export_parquet_quality_type_0 import DemonstrationsExportParquetQualityType0
from ...models.demonstrations_export_parquet_source_type_0 import DemonstrationsExportParquetSourceType0
from ...models.error_out import ErrorOut
from ...types import File, FileTypes
from ...types import UNSET, Unset
from io import BytesIO
from typing import cast
import datetime



def _get_kwargs(
    *,
    player: None | str | Unset = UNSET,
    success: bool | None | Unset = UNSET,
    source: DemonstrationsExportParquetSourceType0 | None | Unset = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    min_length: int | None | Unset = UNSET,
    game_id: None | str | Unset = UNSET,
    study: None | str | Unset = UNSET,
    session: None | str | Unset = UNSET,
    include_excluded: bool | Unset = False,
    excluded: bool | None | Unset = UNSET,
    quality: DemonstrationsExportParquetQualityType0 | None | Unset = UNSET,

) -> dict[str, Any]:
    

    

    params: dict[str, Any] = {}

    json_player: None | str | Unset
    if isinstance(player, Unset):
        json_player = UNSET
    else:
        json_player = player
    params["player"] = json_player

    json_success: bool | None | Unset
    if isinstance(success, Unset):
        json_success = UNSET
    else:
        json_success = success
    params["success"] = json_success

    json_source: None | str | Unset
    if isinstance(source, Unset):
        json_source = UNSET
    elif isinstance(source, DemonstrationsExportParquetSourceType0):
        json_source = source.value
    else:
        json_source = source
    params["source"] = json_source

    json_since: None | str | Unset
    if isinstance(since, Unset):
        json_since = UNSET
    elif isinstance(since, datetime.datetime):
        json_since = since.isoformat()
    else:
        json_since = since
    params["since"] = json_since

    json_until: None | str | Unset
    if isinstance(until, Unset):
        json_until = UNSET
    elif isinstance(until, datetime.datetime):
        json_until = until.isoformat()
    else:
        json_until = until
    params["until"] = json_until

    json_min_length: int | None | Unset
    if isinstance(min_length, Unset):
        json_min_length = UNSET
    else:
        json_min_length = min_length
    params["min_length"] = json_min_length

    json_game_id: None | str | Unset
    if isinstance(game_id, Unset):
        json_game_id = UNSET
    else:
        json_game_id = game_id
    params["game_id"] = json_game_id

    json_study: None | str | Unset
    if isinstance(study, Unset):
        json_study = UNSET
    else:
        json_study = study
    params["study"] = json_study

    json_session: None | str | Unset
    if isinstance(session, Unset):
        json_session = UNSET
    else:
        json_session = session
    params["session"] = json_session

    params["include_excluded"] = include_excluded

    json_excluded: bool | None | Unset
    if isinstance(excluded, Unset):
        json_excluded = UNSET
    else:
        json_excluded = excluded
    params["excluded"] = json_excluded

    json_quality: None | str | Unset
    if isinstance(quality, Unset):
        json_quality = UNSET
    elif isinstance(quality, DemonstrationsExportParquetQualityType0):
        json_quality = quality.value
    else:
        json_quality = quality
    params["quality"] = json_quality


    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}


    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/demonstrations/export.parquet",
        "params": params,
    }


    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | File | None:
    if response.status_code == 200:
        response_200 = File(
             payload = BytesIO(response.content)
        )



        return response_200

    if response.status_code == 401:
        response_401 = ErrorOut.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = ErrorOut.from_dict(response.json())



        return response_403

    if response.status_code == 404:
        response_404 = ErrorOut.from_dict(response.json())



        return response_404

    if response.status_code == 422:
        response_422 = ErrorOut.from_dict(response.json())



        return response_422

    if response.status_code == 500:
        response_500 = ErrorOut.from_dict(response.json())



        return response_500

    if response.status_code == 501:
        response_501 = ErrorOut.from_dict(response.json())



        return response_501

    if response.status_code == 503:
        response_503 = ErrorOut.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | File]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    player: None | str | Unset = UNSET,
    success: bool | None | Unset = UNSET,
    source: DemonstrationsExportParquetSourceType0 | None | Unset = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    min_length: int | None | Unset = UNSET,
    game_id: None | str | Unset = UNSET,
    study: None | str | Unset = UNSET,
    session: None | str | Unset = UNSET,
    include_excluded: bool | Unset = False,
    excluded: bool | None | Unset = UNSET,
    quality: DemonstrationsExportParquetQualityType0 | None | Unset = UNSET,

) -> Response[ErrorOut | File]:
    """ Export Parquet

     The matching episodes as a LeRobot-v3-style Parquet dataset (``meta/info.json``, ``meta/episodes/``,
    ``data/``), zipped. 404 ``no_demonstrations`` when the filter matches nothing (as the other
    exports);
    501 ``extra_missing`` when the server was installed without pyarrow (``pip install
    'demoshape[parquet]'``).

    Args:
        player (None | str | Unset):
        success (bool | None | Unset):
        source (DemonstrationsExportParquetSourceType0 | None | Unset):
        since (datetime.datetime | None | Unset): ISO 8601 date or date-time
        until (datetime.datetime | None | Unset): ISO 8601 date or date-time
        min_length (int | None | Unset):
        game_id (None | str | Unset):
        study (None | str | Unset): a study's slug
        session (None | str | Unset): a session id
        include_excluded (bool | Unset): list the excluded episodes too Default: False.
        excluded (bool | None | Unset): only the excluded (true) or included (false)
        quality (DemonstrationsExportParquetQualityType0 | None | Unset): only this effective
            quality; none: without one

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | File]
     """


    kwargs = _get_kwargs(
        player=player,
success=success,
source=source,
since=since,
until=until,
min_length=min_length,
game_id=game_id,
study=study,
session=session,
include_excluded=include_excluded,
excluded=excluded,
quality=quality,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    player: None | str | Unset = UNSET,
    success: bool | None | Unset = UNSET,
    source: DemonstrationsExportParquetSourceType0 | None | Unset = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    min_length: int | None | Unset = UNSET,
    game_id: None | str | Unset = UNSET,
    study: None | str | Unset = UNSET,
    session: None | str | Unset = UNSET,
    include_excluded: bool | Unset = False,
    excluded: bool | None | Unset = UNSET,
    quality: DemonstrationsExportParquetQualityType0 | None | Unset = UNSET,

) -> ErrorOut | File | None:
    """ Export Parquet

     The matching episodes as a LeRobot-v3-style Parquet dataset (``meta/info.json``, ``meta/episodes/``,
    ``data/``), zipped. 404 ``no_demonstrations`` when the filter matches nothing (as the other
    exports);
    501 ``extra_missing`` when the server was installed without pyarrow (``pip install
    'demoshape[parquet]'``).

    Args:
        player (None | str | Unset):
        success (bool | None | Unset):
        source (DemonstrationsExportParquetSourceType0 | None | Unset):
        since (datetime.datetime | None | Unset): ISO 8601 date or date-time
        until (datetime.datetime | None | Unset): ISO 8601 date or date-time
        min_length (int | None | Unset):
        game_id (None | str | Unset):
        study (None | str | Unset): a study's slug
        session (None | str | Unset): a session id
        include_excluded (bool | Unset): list the excluded episodes too Default: False.
        excluded (bool | None | Unset): only the excluded (true) or included (false)
        quality (DemonstrationsExportParquetQualityType0 | None | Unset): only this effective
            quality; none: without one

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | File
     """


    return sync_detailed(
        client=client,
player=player,
success=success,
source=source,
since=since,
until=until,
min_length=min_length,
game_id=game_id,
study=study,
session=session,
include_excluded=include_excluded,
excluded=excluded,
quality=quality,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    player: None | str | Unset = UNSET,
    success: bool | None | Unset = UNSET,
    source: DemonstrationsExportParquetSourceType0 | None | Unset = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    min_length: int | None | Unset = UNSET,
    game_id: None | str | Unset = UNSET,
    study: None | str | Unset = UNSET,
    session: None | str | Unset = UNSET,
    include_excluded: bool | Unset = False,
    excluded: bool | None | Unset = UNSET,
    quality: DemonstrationsExportParquetQualityType0 | None | Unset = UNSET,

) -> Response[ErrorOut | File]:
    """ Export Parquet

     The matching episodes as a LeRobot-v3-style Parquet dataset (``meta/info.json``, ``meta/episodes/``,
    ``data/``), zipped. 404 ``no_demonstrations`` when the filter matches nothing (as the other
    exports);
    501 ``extra_missing`` when the server was installed without pyarrow (``pip install
    'demoshape[parquet]'``).

    Args:
        player (None | str | Unset):
        success (bool | None | Unset):
        source (DemonstrationsExportParquetSourceType0 | None | Unset):
        since (datetime.datetime | None | Unset): ISO 8601 date or date-time
        until (datetime.datetime | None | Unset): ISO 8601 date or date-time
        min_length (int | None | Unset):
        game_id (None | str | Unset):
        study (None | str | Unset): a study's slug
        session (None | str | Unset): a session id
        include_excluded (bool | Unset): list the excluded episodes too Default: False.
        excluded (bool | None | Unset): only the excluded (true) or included (false)
        quality (DemonstrationsExportParquetQualityType0 | None | Unset): only this effective
            quality; none: without one

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | File]
     """


    kwargs = _get_kwargs(
        player=player,
success=success,
source=source,
since=since,
until=until,
min_length=min_length,
game_id=game_id,
study=study,
session=session,
include_excluded=include_excluded,
excluded=excluded,
quality=quality,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    player: None | str | Unset = UNSET,
    success: bool | None | Unset = UNSET,
    source: DemonstrationsExportParquetSourceType0 | None | Unset = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    min_length: int | None | Unset = UNSET,
    game_id: None | str | Unset = UNSET,
    study: None | str | Unset = UNSET,
    session: None | str | Unset = UNSET,
    include_excluded: bool | Unset = False,
    excluded: bool | None | Unset = UNSET,
    quality: DemonstrationsExportParquetQualityType0 | None | Unset = UNSET,

) -> ErrorOut | File | None:
    """ Export Parquet

     The matching episodes as a LeRobot-v3-style Parquet dataset (``meta/info.json``, ``meta/episodes/``,
    ``data/``), zipped. 404 ``no_demonstrations`` when the filter matches nothing (as the other
    exports);
    501 ``extra_missing`` when the server was installed without pyarrow (``pip install
    'demoshape[parquet]'``).

    Args:
        player (None | str | Unset):
        success (bool | None | Unset):
        source (DemonstrationsExportParquetSourceType0 | None | Unset):
        since (datetime.datetime | None | Unset): ISO 8601 date or date-time
        until (datetime.datetime | None | Unset): ISO 8601 date or date-time
        min_length (int | None | Unset):
        game_id (None | str | Unset):
        study (None | str | Unset): a study's slug
        session (None | str | Unset): a session id
        include_excluded (bool | Unset): list the excluded episodes too Default: False.
        excluded (bool | None | Unset): only the excluded (true) or included (false)
        quality (DemonstrationsExportParquetQualityType0 | None | Unset): only this effective
            quality; none: without one

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | File
     """


    return (await asyncio_detailed(
        client=client,
player=player,
success=success,
source=source,
since=since,
until=until,
min_length=min_length,
game_id=game_id,
study=study,
session=session,
include_excluded=include_excluded,
excluded=excluded,
quality=quality,

    )).parsed
